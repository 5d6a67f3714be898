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
// Exact box distance, b = half extents. Source: Quilez, "Distance functions" (iquilezles.org/articles/distfunctions).
float sdBox(vec3 p, vec3 b) {
  vec3 q = abs(p) - b;
  return length(max(q, 0.0)) + min(max(q.x, max(q.y, q.z)), 0.0);
}

// Menger sponge bound (box minus three cross-shaped holes per level). Source: Quilez, "Menger fractal" (iquilezles.org/articles/menger).
// @requires: sdBox
float sdMenger(vec3 p, float iterations, float size) {
  vec3 q = p / size;
  float d = sdBox(q, vec3(1.0));
  float s = 1.0;
  for (int i = 0; i < 8; i++) {
    if (float(i) >= iterations) break;
    vec3 a = mod(q * s, 2.0) - 1.0;
    s *= 3.0;
    vec3 r = abs(1.0 - 3.0 * abs(a));
    float da = max(r.x, r.y);
    float db = max(r.y, r.z);
    float dc = max(r.z, r.x);
    float c = (min(da, min(db, dc)) - 1.0) / s;
    d = max(d, c);
  }
  return d * size;
}

// Exact plane dot(p, n) + h = 0, n normalised here (a zero n gives the constant h). Source: Quilez, "Distance functions" (iquilezles.org/articles/distfunctions).
float sdPlane(vec3 p, vec3 n, float h) {
  return dot(p, n / max(length(n), 1e-12)) + h;
}

float sdScene(vec3 p) {
  float sg_d0 = 1e10;
  float sg_d1 = sdPlane(p, vec3(0.0, 1.0, 0.0), -(0.0));
  sg_d0 = min(sg_d0, sg_d1);
  if (length(p - vec3(0.0, 1.0, 0.0)) - 1.73207808 < sg_d0) {
    vec3 sg_p2 = (p - vec3(0.0, 1.0, 0.0));
    float sg_d3 = sdMenger(sg_p2, 4.0, 1.0);
    sg_d0 = min(sg_d0, sg_d3);
  }
  return sg_d0;
}

SgMaterial sceneMaterial(vec3 p) {
  SgMaterial sg_m7 = SgMaterial(vec3(0.55, 0.55, 0.58), 0.0, 0.5, 0.0, vec3(0.0, 0.0, 0.0) * 0.0);
  SgMaterial sg_m10 = SgMaterial(vec3(0.85, 0.78, 0.62), 0.0, 0.5, 0.0, vec3(0.0, 0.0, 0.0) * 0.0);
  float sg_d4 = 1e10;
  SgMaterial sg_m5 = sg_defaultMaterial;
  float sg_d6 = sdPlane(p, vec3(0.0, 1.0, 0.0), -(0.0));
  if (sg_d6 < sg_d4) { sg_d4 = sg_d6; sg_m5 = sg_m7; }
  if (length(p - vec3(0.0, 1.0, 0.0)) - 1.73207808 < sg_d4) {
    vec3 sg_p8 = (p - vec3(0.0, 1.0, 0.0));
    float sg_d9 = sdMenger(sg_p8, 4.0, 1.0);
    if (sg_d9 < sg_d4) { sg_d4 = sg_d9; sg_m5 = sg_m10; }
  }
  return sg_m5;
}

float sdObjects(vec3 p) {
  float sg_d11 = 1e10;
  if (length(p - vec3(0.0, 1.0, 0.0)) - 1.73207808 < sg_d11) {
    vec3 sg_p12 = (p - vec3(0.0, 1.0, 0.0));
    float sg_d13 = sdMenger(sg_p12, 4.0, 1.0);
    sg_d11 = min(sg_d11, sg_d13);
  }
  return sg_d11;
}

float sdGroundPlane(vec3 p) {
  float sg_d14 = sdPlane(p, vec3(0.0, 1.0, 0.0), -(0.0));
  return sg_d14;
}

vec4 sceneGround() {
  return vec4(normalize(vec3(0.0, 1.0, 0.0)), 0.0);
}
