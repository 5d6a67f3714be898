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
// Polynomial smooth minimum (quadratic). Source: Quilez, "Smooth minimum" (iquilezles.org/articles/smin).
float opSmoothUnion(float d1, float d2, float k) {
  float h = clamp(0.5 + 0.5 * (d2 - d1) / max(k, 1e-6), 0.0, 1.0);
  return mix(d2, d1, h) - k * h * (1.0 - h);
}

// Polynomial smooth maximum as -smin(-a, -b). Source: Quilez, "Smooth minimum" (iquilezles.org/articles/smin).
// @requires: opSmoothUnion
float opSmoothIntersection(float d1, float d2, float k) {
  return -opSmoothUnion(-d1, -d2, k);
}

// Exact plane dot(p, n) + h = 0, n normalised here (a zero n gives the constant h). Source: Quilez, "Distance functions" (iquilezles.org/articles/distfunctions).
float sdPlane(vec3 p, vec3 n, float h) {
  return dot(p, n / max(length(n), 1e-12)) + h;
}

// Exact sphere distance. Source: Quilez, "Distance functions" (iquilezles.org/articles/distfunctions).
float sdSphere(vec3 p, float r) {
  return length(p) - r;
}

float sg_def_gyroid(vec3 p, float cells, float thickness, vec3 drift) {
  vec3 q = (p + drift) * cells;
  float g = dot(sin(q), cos(q.yzx));
  return (abs(g) - thickness) / cells;
}

float sdScene(vec3 p) {
  float sg_d0 = 1e10;
  float sg_d1 = sdPlane(p, vec3(0.0, 1.0, 0.0), -(0.0));
  sg_d0 = min(sg_d0, sg_d1);
  if (length(p - vec3(0.0, 1.04999995, 0.0)) - 1.00002003 < sg_d0) {
    vec3 sg_p2 = (p - vec3(0.0, 1.05, 0.0));
    float sg_d3 = sg_def_gyroid(sg_p2, 5.0, 0.25, vec3(0.1, 0.2, 0.0));
    float sg_d4 = sdSphere(sg_p2, 1.0);
    float sg_d5 = opSmoothIntersection(sg_d3, sg_d4, 0.04);
    sg_d0 = min(sg_d0, sg_d5);
  }
  return sg_d0;
}

SgMaterial sceneMaterial(vec3 p) {
  SgMaterial sg_m9 = SgMaterial(vec3(0.55, 0.55, 0.58), 0.0, 0.5, 0.0, vec3(0.0, 0.0, 0.0) * 0.0);
  SgMaterial sg_m14 = SgMaterial(vec3(0.95, 0.55, 0.2), 0.1, 0.4, 0.0, vec3(0.0, 0.0, 0.0) * 0.0);
  float sg_d6 = 1e10;
  SgMaterial sg_m7 = sg_defaultMaterial;
  float sg_d8 = sdPlane(p, vec3(0.0, 1.0, 0.0), -(0.0));
  if (sg_d8 < sg_d6) { sg_d6 = sg_d8; sg_m7 = sg_m9; }
  if (length(p - vec3(0.0, 1.04999995, 0.0)) - 1.00002003 < sg_d6) {
    vec3 sg_p10 = (p - vec3(0.0, 1.05, 0.0));
    float sg_d11 = sg_def_gyroid(sg_p10, 5.0, 0.25, vec3(0.1, 0.2, 0.0));
    float sg_d12 = sdSphere(sg_p10, 1.0);
    float sg_d13 = opSmoothIntersection(sg_d11, sg_d12, 0.04);
    if (sg_d13 < sg_d6) { sg_d6 = sg_d13; sg_m7 = sg_m14; }
  }
  return sg_m7;
}

float sdObjects(vec3 p) {
  float sg_d15 = 1e10;
  if (length(p - vec3(0.0, 1.04999995, 0.0)) - 1.00002003 < sg_d15) {
    vec3 sg_p16 = (p - vec3(0.0, 1.05, 0.0));
    float sg_d17 = sg_def_gyroid(sg_p16, 5.0, 0.25, vec3(0.1, 0.2, 0.0));
    float sg_d18 = sdSphere(sg_p16, 1.0);
    float sg_d19 = opSmoothIntersection(sg_d17, sg_d18, 0.04);
    sg_d15 = min(sg_d15, sg_d19);
  }
  return sg_d15;
}

float sdGroundPlane(vec3 p) {
  float sg_d20 = sdPlane(p, vec3(0.0, 1.0, 0.0), -(0.0));
  return sg_d20;
}

vec4 sceneGround() {
  return vec4(normalize(vec3(0.0, 1.0, 0.0)), 0.0);
}
