// sdfgraph snippet (baked): call sdScene(p) for the distance, sceneMaterial(p) for its SgMaterial.
uniform float sg_time;
struct SgMaterial {
  vec3 color;
  float reflectivity;
  float roughness;
  float metalness;
  vec3 emission;
};
const SgMaterial sg_defaultMaterial = SgMaterial(vec3(0.8, 0.8, 0.8), 0.0, 0.5, 0.0, vec3(0.0));
SgMaterial sg_mixMaterial(SgMaterial a, SgMaterial b, float t) {
  return SgMaterial(mix(a.color, b.color, t), mix(a.reflectivity, b.reflectivity, t), mix(a.roughness, b.roughness, t),
    mix(a.metalness, b.metalness, t), mix(a.emission, b.emission, t));
}
#ifndef SG_LAZY
#define SG_LAZY
float sg_lazy = 1e20;
float sg_lazyFloor = 0.0;
#endif
#define SG_GROUND
// vec2(sin x, cos x) to float32 accuracy on every GPU (built-in sin/cos precision is implementation-defined; SwiftShader's is ~2e-4). Source: Moshier, Cephes Math Library (sinf.c, cosf.c): Cody-Waite reduction by pi/2, minimax polynomials on [-pi/4, pi/4].
vec2 polySinCos(float x) {
  float k = floor(x * 0.6366197723675814 + 0.5);
  // pi/2 in three parts; k * each of the first two is exact in float32 for |k| < 2^13
  float r = ((x - k * 1.5703125) - k * 4.837512969970703e-4) - k * 7.549789954891882e-8;
  float z = r * r;
  float s = r + r * z * (-1.6666654611e-1 + z * (8.3321608736e-3 + z * -1.9515295891e-4));
  float c = 1.0 - 0.5 * z + z * z * (4.166664568298827e-2 + z * (-1.388731625493765e-3 + z * 2.443315711809948e-5));
  float q = k - 4.0 * floor(k * 0.25);
  if (q < 0.5) return vec2(s, c);
  if (q < 1.5) return vec2(c, -s);
  if (q < 2.5) return vec2(-s, -c);
  return vec2(-c, s);
}

// Rodrigues' rotation formula; the point turns by -angle (degrees) so the shape turns by +angle. Source: Rodrigues (1840), en.wikipedia.org/wiki/Rodrigues'_rotation_formula.
// @requires: polySinCos
vec3 opRotateAxis(vec3 p, vec3 axis, float angle) {
  float l = length(axis);
  vec3 k = l > 1e-6 ? axis / l : vec3(0.0, 1.0, 0.0);
  vec2 t = polySinCos(radians(angle));
  float c = t.y;
  float s = -t.x;
  return p * c + cross(k, p) * s + k * (dot(k, p) * (1.0 - c));
}

// Inverse of R = Rx * Ry * Rz (degrees; three.js Euler order 'XYZ'), applied as Rz^T Ry^T Rx^T p. Source: three.js Matrix4.makeRotationFromEuler (threejs.org/docs/#api/en/math/Euler).
// @requires: polySinCos
vec3 opRotateEuler(vec3 p, vec3 angles) {
  vec3 a = radians(angles);
  vec2 t = polySinCos(a.x);
  p = vec3(p.x, t.y * p.y + t.x * p.z, -t.x * p.y + t.y * p.z);
  t = polySinCos(a.y);
  p = vec3(t.y * p.x - t.x * p.z, p.y, t.x * p.x + t.y * p.z);
  t = polySinCos(a.z);
  return vec3(t.y * p.x + t.x * p.y, -t.x * p.x + t.y * p.y, p.z);
}

// Exact plane dot(p, n) + h = 0, n normalised here (a zero n gives the constant h). Source: Quilez, "Distance functions" (iquilezles.org/articles/distfunctions).
float sdPlane(vec3 p, vec3 n, float h) {
  return dot(p, n / max(length(n), 1e-12)) + h;
}

// Torus (p,q)-knot tube bound: nearest of the knot's crossings with the meridian plane and with the cone of equal tube angle, each measured across the strand on the locally flattened torus (sdfgraph, see kinds/fractals/torusKnot.ts); sine displacement after Quilez, "Distance functions" (iquilezles.org/articles/distfunctions) and the paper's knot (section 4).
// @requires: polySinCos
float sdTorusKnot(vec3 pos, float p, float q, float R, float a, float r, float amp, float freq) {
  const float TAU = 6.283185307179586;
  // 4 sin^2(x/2) (1 + CF sin^2(x/2)) equals x^2 at x = pi: with one crossing the chord would shorten the offset there
  const float CF = 1.4674011002723395;
  // whole turns within the loop caps, whatever drives them
  p = clamp(floor(p + 0.5), 1.0, 8.0);
  q = clamp(floor(q + 0.5), 1.0, 8.0);
  float rho = length(pos.xz);
  vec2 v = vec2(rho - R, pos.y);
  float lv = length(v);
  // unit vectors of the axis angle phi and the tube angle th (their angles only feed the crossing positions)
  vec2 uphi = rho > 0.0 ? pos.xz / rho : vec2(1.0, 0.0);
  vec2 uth = lv > 0.0 ? v / lv : vec2(1.0, 0.0);
  float phi = rho > 0.0 ? atan(pos.z, pos.x) : 0.0;
  float th = lv > 0.0 ? atan(v.y, v.x) : 0.0;
  float dt = lv - a;
  float aq = a * q;
  float d2 = 1e20;
  // p meridian crossings at tube angles q (phi + TAU k) / p, stepped by rotating (cos, sin)
  vec2 e = polySinCos(q * phi / p).yx;
  vec2 de = polySinCos(TAU * q / p).yx;
  float cp = p < 1.5 ? CF : 0.0;
  for (int k = 0; k < 8; k++) {
    if (float(k) >= p) break;
    float rc = (R + a * e.x) * p;
    vec2 w = uth - e;
    float s2 = 0.25 * dot(w, w);
    d2 = min(d2, dt * dt + 4.0 * lv * a * (rc * rc / (rc * rc + aq * aq)) * s2 * (1.0 + cp * s2));
    e = vec2(e.x * de.x - e.y * de.y, e.x * de.y + e.y * de.x);
  }
  // q cone crossings at axis angles p (th + TAU j) / q
  float rs = R + a * uth.x;
  float rp = rs * p;
  float kq = aq * aq / (rp * rp + aq * aq);
  vec2 g = polySinCos(p * th / q).yx;
  vec2 dg = polySinCos(TAU * p / q).yx;
  float cq = q < 1.5 ? CF : 0.0;
  for (int j = 0; j < 8; j++) {
    if (float(j) >= q) break;
    vec2 w = uphi - g;
    float s2 = 0.25 * dot(w, w);
    d2 = min(d2, dt * dt + 4.0 * rho * rs * kq * s2 * (1.0 + cq * s2));
    g = vec2(g.x * dg.x - g.y * dg.y, g.x * dg.y + g.y * dg.x);
  }
  float d = sqrt(max(d2, 0.0)) - r;
  return d + amp * polySinCos(freq * pos.x).x * polySinCos(freq * pos.y).x * polySinCos(freq * pos.z).x;
}

float sdScene(vec3 p) {
  float sg_v4 = (sg_time * 1.0);
  float sg_v5 = (sg_v4 * 30.0);
  float sg_d0 = 1e10;
  float sg_d1 = sdPlane(p, vec3(0.0, 1.0, 0.0), -(0.0));
  sg_d0 = min(sg_d0, sg_d1);
  if (length(p - vec3(0.0, 1.75, 0.0)) - 1.62002623 < sg_d0) {
    vec3 sg_p2 = (p - vec3(0.0, 1.75, 0.0));
    vec3 sg_p3 = opRotateEuler(sg_p2, vec3(90.0, 0.0, 0.0));
    vec3 sg_p6 = opRotateAxis(sg_p3, vec3(0.0, 1.0, 0.0), sg_v5);
    float sg_d7 = sdTorusKnot(sg_p6, 2.0, 3.0, 1.0, 0.4, 0.18, 0.04, 12.0);
    sg_d0 = min(sg_d0, sg_d7);
  }
  return sg_d0;
}

SgMaterial sceneMaterial(vec3 p) {
  SgMaterial sg_m11 = SgMaterial(vec3(0.55, 0.55, 0.58), 0.0, 0.5, 0.0, vec3(0.0, 0.0, 0.0) * 0.0);
  float sg_v14 = (sg_time * 1.0);
  float sg_v15 = (sg_v14 * 30.0);
  SgMaterial sg_m18 = SgMaterial(vec3(0.9, 0.35, 0.2), 0.2, 0.5, 0.0, vec3(0.0, 0.0, 0.0) * 0.0);
  float sg_d8 = 1e10;
  SgMaterial sg_m9 = sg_defaultMaterial;
  float sg_d10 = sdPlane(p, vec3(0.0, 1.0, 0.0), -(0.0));
  if (sg_d10 < sg_d8) { sg_d8 = sg_d10; sg_m9 = sg_m11; }
  if (length(p - vec3(0.0, 1.75, 0.0)) - 1.62002623 < sg_d8) {
    vec3 sg_p12 = (p - vec3(0.0, 1.75, 0.0));
    vec3 sg_p13 = opRotateEuler(sg_p12, vec3(90.0, 0.0, 0.0));
    vec3 sg_p16 = opRotateAxis(sg_p13, vec3(0.0, 1.0, 0.0), sg_v15);
    float sg_d17 = sdTorusKnot(sg_p16, 2.0, 3.0, 1.0, 0.4, 0.18, 0.04, 12.0);
    if (sg_d17 < sg_d8) { sg_d8 = sg_d17; sg_m9 = sg_m18; }
  }
  return sg_m9;
}

float sdObjects(vec3 p) {
  float sg_v22 = (sg_time * 1.0);
  float sg_v23 = (sg_v22 * 30.0);
  float sg_d19 = 1e10;
  if (length(p - vec3(0.0, 1.75, 0.0)) - 1.62002623 < sg_d19) {
    vec3 sg_p20 = (p - vec3(0.0, 1.75, 0.0));
    vec3 sg_p21 = opRotateEuler(sg_p20, vec3(90.0, 0.0, 0.0));
    vec3 sg_p24 = opRotateAxis(sg_p21, vec3(0.0, 1.0, 0.0), sg_v23);
    float sg_d25 = sdTorusKnot(sg_p24, 2.0, 3.0, 1.0, 0.4, 0.18, 0.04, 12.0);
    sg_d19 = min(sg_d19, sg_d25);
  }
  return sg_d19;
}

float sdGroundPlane(vec3 p) {
  float sg_d26 = sdPlane(p, vec3(0.0, 1.0, 0.0), -(0.0));
  return sg_d26;
}

vec4 sceneGround() {
  return vec4(normalize(vec3(0.0, 1.0, 0.0)), 0.0);
}
