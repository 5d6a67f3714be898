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
// Exact plane dot(p, n) + h = 0, n normalised here (a zero n gives the constant h). Source: Quilez, "Distance functions" (iquilezles.org/articles/distfunctions).
float sdPlane(vec3 p, vec3 n, float h) {
  return dot(p, n / max(length(n), 1e-12)) + h;
}

// Sierpinski tetrahedron by folding, tetrahedron as the base shape. Source: Hvidtfeldt Christensen (Syntopia), "Distance Estimated 3D Fractals (III): Folding Space" (blog.hvidtfeldts.net, 2011), after Knighty.
float sdSierpinski(vec3 p, float iterations, float scale, float size) {
  vec3 z = p / size;
  float m = 1.0;
  for (int i = 0; i < 16; i++) {
    if (float(i) >= iterations) break;
    // reflections in the symmetry planes through the vertex (1,1,1)
    if (z.x + z.y < 0.0) z.xy = -z.yx;
    if (z.x + z.z < 0.0) z.xz = -z.zx;
    if (z.y + z.z < 0.0) z.zy = -z.yz;
    z = z * scale - (scale - 1.0);
    m *= scale;
  }
  // regular tetrahedron with vertices (1,1,1), (1,-1,-1), (-1,1,-1), (-1,-1,1): its four face planes
  float t = max(max(z.x + z.y - z.z, z.x - z.y + z.z), max(-z.x + z.y + z.z, -z.x - z.y - z.z));
  return (t - 1.0) / sqrt(3.0) / m * size;
}

float sdScene(vec3 p) {
  float sg_d0 = 1e10;
  float sg_d1 = sdPlane(p, sg_P[3].xyz, -(sg_P[4].x));
  sg_d0 = min(sg_d0, sg_d1);
  if (length(p - sg_B[0].xyz) - sg_B[0].w < sg_d0) {
    vec3 sg_p2 = (p - sg_P[8].xyz);
    float sg_d3 = sdSierpinski(sg_p2, sg_P[7].y, sg_P[7].z, sg_P[7].w);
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
    float sg_d9 = sdSierpinski(sg_p8, sg_P[7].y, sg_P[7].z, sg_P[7].w);
    if (sg_d9 < sg_d4) { sg_d4 = sg_d9; sg_m5 = sg_m10; }
  }
  return sg_m5;
}

float sdObjects(vec3 p) {
  float sg_d11 = 1e10;
  if (length(p - sg_B[0].xyz) - sg_B[0].w < sg_d11) {
    vec3 sg_p12 = (p - sg_P[8].xyz);
    float sg_d13 = sdSierpinski(sg_p12, sg_P[7].y, sg_P[7].z, sg_P[7].w);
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
