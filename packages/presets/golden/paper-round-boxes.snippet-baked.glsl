// sdfgraph snippet (baked): call sdScene(p) for the distance, sceneMaterial(p) for its SgMaterial.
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
// Infinite repetition with period c; a period of 0 leaves that axis alone. Source: Quilez, "Distance functions", opRepetition (round(x) written floor(x + 0.5)).
vec3 opRep(vec3 p, vec3 c) {
  vec3 s = max(c, 0.0);
  return p - s * floor(p / max(s, 1e-6) + 0.5);
}

// Exact plane dot(p, n) + h = 0, n normalised here (a zero n gives the constant h). Source: Quilez, "Distance functions" (iquilezles.org/articles/distfunctions).
float sdPlane(vec3 p, vec3 n, float h) {
  return dot(p, n / max(length(n), 1e-12)) + h;
}

// Exact rounded box: b = outer half extents, r = corner radius (clamped to the smallest half extent so the result stays exact). Source: Quilez, "Distance functions" (iquilezles.org/articles/distfunctions).
float sdRoundBox(vec3 p, vec3 b, float r) {
  r = min(r, min(b.x, min(b.y, b.z)));
  vec3 q = abs(p) - b + r;
  return length(max(q, 0.0)) + min(max(q.x, max(q.y, q.z)), 0.0) - r;
}

float sdScene(vec3 p) {
  float sg_d0 = 1e10;
  float sg_d1 = sdPlane(p, vec3(0.0, 1.0, 0.0), -(0.0));
  sg_d0 = min(sg_d0, sg_d1);
  vec3 sg_p2 = opRep(p, vec3(1.4, 0.0, 1.4));
  vec3 sg_p3 = (sg_p2 - vec3(0.0, 0.35, 0.0));
  float sg_d4 = sdRoundBox(sg_p3, vec3(0.35, 0.35, 0.35), 0.12);
  sg_d0 = min(sg_d0, sg_d4);
  return sg_d0;
}

SgMaterial sceneMaterial(vec3 p) {
  SgMaterial sg_m8 = SgMaterial(vec3(0.55, 0.55, 0.58), 0.0, 0.5, 0.0, vec3(0.0, 0.0, 0.0) * 0.0);
  SgMaterial sg_m12 = SgMaterial(vec3(0.85, 0.45, 0.2), 0.15, 0.5, 0.0, vec3(0.0, 0.0, 0.0) * 0.0);
  float sg_d5 = 1e10;
  SgMaterial sg_m6 = sg_defaultMaterial;
  float sg_d7 = sdPlane(p, vec3(0.0, 1.0, 0.0), -(0.0));
  if (sg_d7 < sg_d5) { sg_d5 = sg_d7; sg_m6 = sg_m8; }
  vec3 sg_p9 = opRep(p, vec3(1.4, 0.0, 1.4));
  vec3 sg_p10 = (sg_p9 - vec3(0.0, 0.35, 0.0));
  float sg_d11 = sdRoundBox(sg_p10, vec3(0.35, 0.35, 0.35), 0.12);
  if (sg_d11 < sg_d5) { sg_d5 = sg_d11; sg_m6 = sg_m12; }
  return sg_m6;
}

float sdObjects(vec3 p) {
  float sg_d13 = 1e10;
  vec3 sg_p14 = opRep(p, vec3(1.4, 0.0, 1.4));
  vec3 sg_p15 = (sg_p14 - vec3(0.0, 0.35, 0.0));
  float sg_d16 = sdRoundBox(sg_p15, vec3(0.35, 0.35, 0.35), 0.12);
  sg_d13 = min(sg_d13, sg_d16);
  return sg_d13;
}

float sdGroundPlane(vec3 p) {
  float sg_d17 = sdPlane(p, vec3(0.0, 1.0, 0.0), -(0.0));
  return sg_d17;
}

vec4 sceneGround() {
  return vec4(normalize(vec3(0.0, 1.0, 0.0)), 0.0);
}
