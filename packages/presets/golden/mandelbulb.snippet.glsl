// sdfgraph snippet: set sg_P / sg_B from packUniforms(); sdScene(p) is the distance, sceneMaterial(p) its SgMaterial.
uniform vec4 sg_P[9];
uniform vec4 sg_B[1];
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

// Mandelbulb DE 0.5*log(r)*r/dr with the spherical power map. Source: Quilez, "Mandelbulb" (iquilezles.org/articles/mandelbulb), after White and Nylander (2009).
// @requires: polySinCos
float sdMandelbulb(vec3 p, float power, float iterations, float bailout) {
  vec3 w = p;
  float dr = 1.0;
  float r = length(w);
  for (int i = 0; i < 16; i++) {
    if (float(i) >= iterations || r > bailout) break;
    float rxz = length(w.xz);
    // the polar angle by atan: acos(w.y / r) loses all precision near the poles
    float theta = (rxz == 0.0 && w.y == 0.0) ? 0.0 : atan(rxz, w.y);
    float phi = (w.x == 0.0 && w.z == 0.0) ? 0.0 : atan(w.x, w.z);
    float rp = pow(r, power - 1.0);
    dr = power * rp * dr + 1.0;
    vec2 st = polySinCos(power * theta);
    vec2 sf = polySinCos(power * phi);
    w = p + rp * r * vec3(st.x * sf.x, st.y, st.x * sf.y);
    r = length(w);
  }
  r = max(r, 1e-20);
  // far away 0.5 r log r outgrows the distance; the origin is in the set, so |p| caps it safely
  return min(0.5 * log(r) * r / dr, length(p));
}

// Exact plane dot(p, n) + h = 0, n normalised here (a zero n gives the constant h). Source: Quilez, "Distance functions" (iquilezles.org/articles/distfunctions).
float sdPlane(vec3 p, vec3 n, float h) {
  return dot(p, n / max(length(n), 1e-12)) + h;
}

float sdScene(vec3 p) {
  float sg_d0 = 1e10;
  float sg_d1 = sdPlane(p, sg_P[3].xyz, -(sg_P[4].x));
  sg_d0 = min(sg_d0, sg_d1);
  if (length(p - sg_B[0].xyz) - sg_B[0].w < sg_d0) {
    vec3 sg_p2 = (p - sg_P[8].xyz);
    float sg_d3 = sdMandelbulb(sg_p2, sg_P[7].y, sg_P[7].z, sg_P[7].w);
    sg_d0 = min(sg_d0, sg_d3);
  }
  return sg_d0;
}

SgMaterial sceneMaterial(vec3 p) {
  SgMaterial sg_m7 = SgMaterial(sg_P[0].xyz, sg_P[1].x, sg_P[1].y, sg_P[1].z, sg_P[2].xyz * sg_P[1].w);
  SgMaterial sg_m10 = SgMaterial(sg_P[5].xyz, sg_P[4].y, sg_P[4].z, sg_P[4].w, sg_P[6].xyz * sg_P[7].x);
  float sg_d4 = 1e10;
  SgMaterial sg_m5 = sg_defaultMaterial;
  float sg_d6 = sdPlane(p, sg_P[3].xyz, -(sg_P[4].x));
  if (sg_d6 < sg_d4) { sg_d4 = sg_d6; sg_m5 = sg_m7; }
  if (length(p - sg_B[0].xyz) - sg_B[0].w < sg_d4) {
    vec3 sg_p8 = (p - sg_P[8].xyz);
    float sg_d9 = sdMandelbulb(sg_p8, sg_P[7].y, sg_P[7].z, sg_P[7].w);
    if (sg_d9 < sg_d4) { sg_d4 = sg_d9; sg_m5 = sg_m10; }
  }
  return sg_m5;
}

float sdObjects(vec3 p) {
  float sg_d11 = 1e10;
  if (length(p - sg_B[0].xyz) - sg_B[0].w < sg_d11) {
    vec3 sg_p12 = (p - sg_P[8].xyz);
    float sg_d13 = sdMandelbulb(sg_p12, sg_P[7].y, sg_P[7].z, sg_P[7].w);
    sg_d11 = min(sg_d11, sg_d13);
  }
  return sg_d11;
}

float sdGroundPlane(vec3 p) {
  float sg_d14 = sdPlane(p, sg_P[3].xyz, -(sg_P[4].x));
  return sg_d14;
}

vec4 sceneGround() {
  return vec4(normalize(sg_P[3].xyz), sg_P[4].x);
}
