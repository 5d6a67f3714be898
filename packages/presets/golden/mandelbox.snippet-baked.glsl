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

// Mandelbox DE (|z| - |scale - 1|) / dr, clipped to the box that holds the set. Source: Lowe, "Mandelbox" (fractalforums.com, 2010); DE offset after Rrrola (fractalforums.com, 2010).
// @requires: sdBox
float sdMandelbox(vec3 p, float scale, float minRadius, float fixedRadius, float iterations) {
  float m2 = minRadius * minRadius;
  float f2 = fixedRadius * fixedRadius;
  vec3 z = p;
  float dr = 1.0;
  for (int i = 0; i < 20; i++) {
    if (float(i) >= iterations) break;
    z = clamp(z, -1.0, 1.0) * 2.0 - z;
    // sphere fold: 1 outside fixedRadius, inversion between the radii, constant inside minRadius
    float k = max(f2 / max(dot(z, z), m2), 1.0);
    z = z * (scale * k) + p;
    dr = dr * (abs(scale) * k) + 1.0;
  }
  // Lowe: the set lies in the cube of half size 2(scale+1)/(scale-1) for scale > 1 and 2 for scale < -1
  float h = scale < -1.0 ? 2.0 : 2.0 * (abs(scale) + 1.0) / max(abs(scale) - 1.0, 0.04);
  return max((length(z) - abs(scale - 1.0)) / dr, sdBox(p, vec3(h)));
}

// Exact plane dot(p, n) + h = 0, n normalised here (a zero n gives the constant h). Source: Quilez, "Distance functions" (iquilezles.org/articles/distfunctions).
float sdPlane(vec3 p, vec3 n, float h) {
  return dot(p, n / max(length(n), 1e-12)) + h;
}

float sdScene(vec3 p) {
  float sg_d0 = 1e10;
  float sg_d1 = sdPlane(p, vec3(0.0, 1.0, 0.0), -(0.0));
  sg_d0 = min(sg_d0, sg_d1);
  if (length(p - vec3(0.0, 1.60000002, 0.0)) - 1.73207808 < sg_d0) {
    vec3 sg_p2 = (p - vec3(0.0, 1.6, 0.0));
    vec3 sg_p3 = (sg_p2 / 0.5);
    float sg_d4 = sdMandelbox(sg_p3, (-2.0), 0.5, 1.0, 16.0);
    float sg_d5 = (sg_d4 * abs(0.5));
    sg_d0 = min(sg_d0, sg_d5);
  }
  return sg_d0;
}

SgMaterial sceneMaterial(vec3 p) {
  SgMaterial sg_m9 = SgMaterial(vec3(0.55, 0.55, 0.58), 0.0, 0.5, 0.0, vec3(0.0, 0.0, 0.0) * 0.0);
  SgMaterial sg_m14 = SgMaterial(vec3(0.55, 0.7, 0.9), 0.0, 0.5, 0.0, vec3(0.0, 0.0, 0.0) * 0.0);
  float sg_d6 = 1e10;
  SgMaterial sg_m7 = sg_defaultMaterial;
  float sg_d8 = sdPlane(p, vec3(0.0, 1.0, 0.0), -(0.0));
  if (sg_d8 < sg_d6) { sg_d6 = sg_d8; sg_m7 = sg_m9; }
  if (length(p - vec3(0.0, 1.60000002, 0.0)) - 1.73207808 < sg_d6) {
    vec3 sg_p10 = (p - vec3(0.0, 1.6, 0.0));
    vec3 sg_p11 = (sg_p10 / 0.5);
    float sg_d12 = sdMandelbox(sg_p11, (-2.0), 0.5, 1.0, 16.0);
    float sg_d13 = (sg_d12 * abs(0.5));
    if (sg_d13 < sg_d6) { sg_d6 = sg_d13; sg_m7 = sg_m14; }
  }
  return sg_m7;
}

float sdObjects(vec3 p) {
  float sg_d15 = 1e10;
  if (length(p - vec3(0.0, 1.60000002, 0.0)) - 1.73207808 < sg_d15) {
    vec3 sg_p16 = (p - vec3(0.0, 1.6, 0.0));
    vec3 sg_p17 = (sg_p16 / 0.5);
    float sg_d18 = sdMandelbox(sg_p17, (-2.0), 0.5, 1.0, 16.0);
    float sg_d19 = (sg_d18 * abs(0.5));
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
