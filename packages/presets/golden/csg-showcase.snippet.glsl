// sdfgraph snippet: set sg_P / sg_B from packUniforms(); sdScene(p) is the distance, sceneMaterial(p) its SgMaterial.
uniform vec4 sg_P[30];
uniform vec4 sg_B[2];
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
#ifndef SG_ZERO
#define SG_ZERO 0
#endif
#define SG_GROUND
// Chamfered intersection: a 45-degree bevel of size r. Source: hg_sdf / Mercury, fOpIntersectionChamfer (mercury.sexy/hg_sdf).
float fOpIntersectionChamfer(float a, float b, float r) {
  return max(max(a, b), (a + r + b) * sqrt(0.5));
}

// Chamfered difference a minus b. Source: hg_sdf / Mercury, fOpDifferenceChamfer (mercury.sexy/hg_sdf).
// @requires: fOpIntersectionChamfer
float fOpDifferenceChamfer(float a, float b, float r) {
  return fOpIntersectionChamfer(a, -b, r);
}

// Union with a quarter-circle fillet of radius r. Source: hg_sdf / Mercury, fOpUnionRound (mercury.sexy/hg_sdf).
float fOpUnionRound(float a, float b, float r) {
  vec2 u = max(vec2(r - a, r - b), vec2(0.0));
  return max(r, min(a, b)) - length(u);
}

// Repetition with period c limited to cells -l..l on each axis. Source: Quilez, "Distance functions", opLimitedRepetition (opRepLim).
vec3 opRepLim(vec3 p, vec3 c, vec3 l) {
  vec3 s = max(c, 0.0);
  vec3 n = max(l, 0.0);
  return p - s * clamp(floor(p / max(s, 1e-6) + 0.5), -n, n);
}

// Polynomial smooth minimum (quadratic). Source: Quilez, "Smooth minimum" (iquilezles.org/articles/smin).
float opSmoothUnion(float d1, float d2, float k) {
  float h = clamp(0.5 + 0.5 * (d2 - d1) / max(k, 1e-6), 0.0, 1.0);
  return mix(d2, d1, h) - k * h * (1.0 - h);
}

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

// Twist around the y axis by k radians per unit of height. Source: Quilez, "Distance functions", opTwist (y kept as y).
// @requires: polySinCos
vec3 opTwist(vec3 p, float k) {
  vec2 t = polySinCos(k * p.y);
  float c = t.y;
  float s = t.x;
  return vec3(c * p.x + s * p.z, p.y, -s * p.x + c * p.z);
}

// Exact box distance, b = half extents. Source: Quilez, "Distance functions" (iquilezles.org/articles/distfunctions).
float sdBox(vec3 p, vec3 b) {
  vec3 q = abs(p) - b;
  return length(max(q, 0.0)) + min(max(q.x, max(q.y, q.z)), 0.0);
}

// Exact capped cylinder along y: h = half height, r = radius. Source: Quilez, "Distance functions" (iquilezles.org/articles/distfunctions).
float sdCappedCylinder(vec3 p, float h, float r) {
  vec2 d = abs(vec2(length(p.xz), p.y)) - vec2(r, h);
  return min(max(d.x, d.y), 0.0) + length(max(d, 0.0));
}

// Exact plane dot(p, n) + h = 0, n normalised here (a zero n gives the constant h). Source: Quilez, "Distance functions" (iquilezles.org/articles/distfunctions).
float sdPlane(vec3 p, vec3 n, float h) {
  return dot(p, n / max(length(n), 1e-12)) + h;
}

// Exact sphere distance. Source: Quilez, "Distance functions" (iquilezles.org/articles/distfunctions).
float sdSphere(vec3 p, float r) {
  return length(p) - r;
}

float sdScene(vec3 p) {
  float sg_d0 = 1e10;
  float sg_d1 = sdPlane(p, sg_P[3].xyz, -(sg_P[4].x));
  sg_d0 = min(sg_d0, sg_d1);
  vec3 sg_p2 = (p - sg_P[22].xyz);
  vec3 sg_p3 = opRepLim(sg_p2, sg_P[26].xyz, sg_P[27].xyz);
  vec3 sg_p4 = opTwist(sg_p3, sg_P[28].x);
  float sg_d5 = sdBox(sg_p4, sg_P[29].xyz);
  sg_d0 = min(sg_d0, sg_d5);
  float sg_c6 = length(p - sg_B[0].xyz) - sg_B[0].w;
  float sg_c7 = length(p - sg_B[1].xyz) - sg_B[1].w;
  for (int sg_k8 = SG_ZERO; sg_k8 < 2; sg_k8++) {
    float sg_n9 = min(sg_c6, sg_c7);
    if (!(sg_n9 < sg_d0)) break;
    if (sg_n9 == sg_c6) {
      sg_c6 = 1e20;
      if (sg_n9 > sg_lazyFloor && sg_n9 > sg_lazy * sg_B[0].w) sg_d0 = min(sg_d0, sg_n9); else {
        vec3 sg_p10 = (p - sg_P[5].xyz);
        vec3 sg_p11 = (sg_p10 - sg_P[9].xyz);
        float sg_d12 = sdSphere(sg_p11, sg_P[7].z);
        vec3 sg_p13 = (sg_p10 - sg_P[13].xyz);
        float sg_d14 = sdBox(sg_p13, sg_P[14].xyz);
        float sg_d15 = opSmoothUnion(sg_d12, sg_d14, sg_P[4].y);
        sg_d0 = min(sg_d0, sg_d15);
      }
    } else {
      sg_c7 = 1e20;
      if (sg_n9 > sg_lazyFloor && sg_n9 > sg_lazy * sg_B[1].w) sg_d0 = min(sg_d0, sg_n9); else {
        vec3 sg_p16 = (p - sg_P[15].xyz);
        float sg_d17 = sdBox(sg_p16, sg_P[20].xyz);
        float sg_d18 = sdSphere(sg_p16, sg_P[19].y);
        float sg_d19 = fOpDifferenceChamfer(sg_d17, sg_d18, sg_P[19].x);
        vec3 sg_p20 = (sg_p16 - sg_P[21].xyz);
        float sg_d21 = sdCappedCylinder(sg_p20, sg_P[19].z, sg_P[19].w);
        float sg_d22 = fOpUnionRound(sg_d19, sg_d21, sg_P[17].w);
        sg_d0 = min(sg_d0, sg_d22);
      }
    }
  }
  return sg_d0;
}

SgMaterial sceneMaterial(vec3 p) {
  SgMaterial sg_m26 = SgMaterial(sg_P[0].xyz, sg_P[1].x, sg_P[1].y, sg_P[1].z, sg_P[2].xyz * sg_P[1].w);
  SgMaterial sg_m31 = SgMaterial(sg_P[23].xyz, sg_P[24].x, sg_P[24].y, sg_P[24].z, sg_P[25].xyz * sg_P[24].w);
  SgMaterial sg_m39 = SgMaterial(sg_P[6].xyz, sg_P[4].z, sg_P[4].w, sg_P[7].x, sg_P[8].xyz * sg_P[7].y);
  SgMaterial sg_m42 = SgMaterial(sg_P[10].xyz, sg_P[7].w, sg_P[11].x, sg_P[11].y, sg_P[12].xyz * sg_P[11].z);
  SgMaterial sg_m52 = SgMaterial(sg_P[16].xyz, sg_P[11].w, sg_P[17].x, sg_P[17].y, sg_P[18].xyz * sg_P[17].z);
  float sg_d23 = 1e10;
  SgMaterial sg_m24 = sg_defaultMaterial;
  float sg_d25 = sdPlane(p, sg_P[3].xyz, -(sg_P[4].x));
  if (sg_d25 < sg_d23) { sg_d23 = sg_d25; sg_m24 = sg_m26; }
  vec3 sg_p27 = (p - sg_P[22].xyz);
  vec3 sg_p28 = opRepLim(sg_p27, sg_P[26].xyz, sg_P[27].xyz);
  vec3 sg_p29 = opTwist(sg_p28, sg_P[28].x);
  float sg_d30 = sdBox(sg_p29, sg_P[29].xyz);
  if (sg_d30 < sg_d23) { sg_d23 = sg_d30; sg_m24 = sg_m31; }
  float sg_c32 = length(p - sg_B[0].xyz) - sg_B[0].w;
  float sg_c33 = length(p - sg_B[1].xyz) - sg_B[1].w;
  for (int sg_k34 = SG_ZERO; sg_k34 < 2; sg_k34++) {
    float sg_n35 = min(sg_c32, sg_c33);
    if (!(sg_n35 < sg_d23)) break;
    if (sg_n35 == sg_c32) {
      sg_c32 = 1e20;
      vec3 sg_p36 = (p - sg_P[5].xyz);
      vec3 sg_p37 = (sg_p36 - sg_P[9].xyz);
      float sg_d38 = sdSphere(sg_p37, sg_P[7].z);
      vec3 sg_p40 = (sg_p36 - sg_P[13].xyz);
      float sg_d41 = sdBox(sg_p40, sg_P[14].xyz);
      float sg_d43 = opSmoothUnion(sg_d38, sg_d41, sg_P[4].y);
      SgMaterial sg_m44 = sg_mixMaterial(sg_m39, sg_m42, (1.0 - clamp(0.5 + 0.5 * (sg_d41 - sg_d38) / max(sg_P[4].y, 1e-6), 0.0, 1.0)));
      if (sg_d43 < sg_d23) { sg_d23 = sg_d43; sg_m24 = sg_m44; }
    } else {
      sg_c33 = 1e20;
      vec3 sg_p45 = (p - sg_P[15].xyz);
      float sg_d46 = sdBox(sg_p45, sg_P[20].xyz);
      float sg_d47 = sdSphere(sg_p45, sg_P[19].y);
      float sg_d48 = fOpDifferenceChamfer(sg_d46, sg_d47, sg_P[19].x);
      vec3 sg_p49 = (sg_p45 - sg_P[21].xyz);
      float sg_d50 = sdCappedCylinder(sg_p49, sg_P[19].z, sg_P[19].w);
      float sg_d51 = fOpUnionRound(sg_d48, sg_d50, sg_P[17].w);
      if (sg_d51 < sg_d23) { sg_d23 = sg_d51; sg_m24 = sg_m52; }
    }
  }
  return sg_m24;
}

float sdObjects(vec3 p) {
  float sg_d53 = 1e10;
  vec3 sg_p54 = (p - sg_P[22].xyz);
  vec3 sg_p55 = opRepLim(sg_p54, sg_P[26].xyz, sg_P[27].xyz);
  vec3 sg_p56 = opTwist(sg_p55, sg_P[28].x);
  float sg_d57 = sdBox(sg_p56, sg_P[29].xyz);
  sg_d53 = min(sg_d53, sg_d57);
  float sg_c58 = length(p - sg_B[0].xyz) - sg_B[0].w;
  float sg_c59 = length(p - sg_B[1].xyz) - sg_B[1].w;
  for (int sg_k60 = SG_ZERO; sg_k60 < 2; sg_k60++) {
    float sg_n61 = min(sg_c58, sg_c59);
    if (!(sg_n61 < sg_d53)) break;
    if (sg_n61 == sg_c58) {
      sg_c58 = 1e20;
      if (sg_n61 > sg_lazyFloor && sg_n61 > sg_lazy * sg_B[0].w) sg_d53 = min(sg_d53, sg_n61); else {
        vec3 sg_p62 = (p - sg_P[5].xyz);
        vec3 sg_p63 = (sg_p62 - sg_P[9].xyz);
        float sg_d64 = sdSphere(sg_p63, sg_P[7].z);
        vec3 sg_p65 = (sg_p62 - sg_P[13].xyz);
        float sg_d66 = sdBox(sg_p65, sg_P[14].xyz);
        float sg_d67 = opSmoothUnion(sg_d64, sg_d66, sg_P[4].y);
        sg_d53 = min(sg_d53, sg_d67);
      }
    } else {
      sg_c59 = 1e20;
      if (sg_n61 > sg_lazyFloor && sg_n61 > sg_lazy * sg_B[1].w) sg_d53 = min(sg_d53, sg_n61); else {
        vec3 sg_p68 = (p - sg_P[15].xyz);
        float sg_d69 = sdBox(sg_p68, sg_P[20].xyz);
        float sg_d70 = sdSphere(sg_p68, sg_P[19].y);
        float sg_d71 = fOpDifferenceChamfer(sg_d69, sg_d70, sg_P[19].x);
        vec3 sg_p72 = (sg_p68 - sg_P[21].xyz);
        float sg_d73 = sdCappedCylinder(sg_p72, sg_P[19].z, sg_P[19].w);
        float sg_d74 = fOpUnionRound(sg_d71, sg_d73, sg_P[17].w);
        sg_d53 = min(sg_d53, sg_d74);
      }
    }
  }
  return sg_d53;
}

float sdGroundPlane(vec3 p) {
  float sg_d75 = sdPlane(p, sg_P[3].xyz, -(sg_P[4].x));
  return sg_d75;
}

vec4 sceneGround() {
  return vec4(normalize(sg_P[3].xyz), sg_P[4].x);
}
