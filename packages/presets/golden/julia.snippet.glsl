// sdfgraph snippet: set sg_P / sg_B from packUniforms(); sdScene(p) is the distance, sceneMaterial(p) its SgMaterial.
uniform vec4 sg_P[10];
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

// Quaternion Julia set z -> z^2 + c on the slice (x, y, z, 0), DE 0.5*|z|*log(|z|/L)/|dz| to the level |z_N| = R. Source: Quilez, "3D Julia sets" (iquilezles.org/articles/juliasets3d); Crane, "Ray Tracing Quaternion Julia Sets on the GPU" (2004).
float sdQuaternionJulia(vec3 p, vec3 c, float cw, float iterations) {
  vec4 cq = vec4(c, cw);
  // for |z| > R = 0.5 + sqrt(0.25 + |c|), |z^2 + c| >= |z|^2 - |c| > |z|: the filled set K lies within R
  float R = 0.5 + sqrt(0.25 + length(cq));
  vec4 z = vec4(p, 0.0);
  float md2 = 1.0;
  float mz2 = dot(z, z);
  float n = 0.0;
  for (int i = 0; i < 16; i++) {
    // bail out at |z| > 16 as Quilez does: a farther bailout needs more iterations than the cap to escape
    if (float(i) >= iterations || mz2 > 256.0) break;
    // |dz|^2 -> 4 |z|^2 |dz|^2, floored so that the critical point z = 0 cannot zero it
    md2 = max(md2 * 4.0 * mz2, 1e-20);
    z = vec4(z.x * z.x - dot(z.yzw, z.yzw), 2.0 * z.x * z.yzw) + cq;
    mz2 = dot(z, z);
    n += 1.0;
  }
  mz2 = max(mz2, 1e-20);
  // The surface is |z_N| = R, not |z_N| = 1: K maps into itself within R, so none of it is carved away (with 1, the
  // points of K whose last iterate lies between 1 and R read as outside: thin onion-shell gaps). Escaped after n of N
  // iterations, that level is |z_n| = L = R^(2^(n-N)), which squares with |z|, so the DE is continuous across escapes.
  float d = 0.25 * sqrt(mz2 / md2) * (log(mz2) - exp2(n - min(iterations, 16.0)) * 2.0 * log(R));
  // far away 0.5 |z| log|z| outgrows the distance, which |p| + R caps;
  // near preimages of the critical point |dz| -> 0 blows the estimate up, which -R (inside) and |p| + R cap
  return clamp(d, -R, length(p) + R);
}

float sdScene(vec3 p) {
  float sg_d0 = 1e10;
  float sg_d1 = sdPlane(p, sg_P[3].xyz, -(sg_P[4].x));
  sg_d0 = min(sg_d0, sg_d1);
  if (length(p - sg_B[0].xyz) - sg_B[0].w < sg_d0) {
    vec3 sg_p2 = (p - sg_P[8].xyz);
    float sg_d3 = sdQuaternionJulia(sg_p2, sg_P[9].xyz, sg_P[7].y, sg_P[7].z);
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
    float sg_d9 = sdQuaternionJulia(sg_p8, sg_P[9].xyz, sg_P[7].y, sg_P[7].z);
    if (sg_d9 < sg_d4) { sg_d4 = sg_d9; sg_m5 = sg_m10; }
  }
  return sg_m5;
}

float sdObjects(vec3 p) {
  float sg_d11 = 1e10;
  if (length(p - sg_B[0].xyz) - sg_B[0].w < sg_d11) {
    vec3 sg_p12 = (p - sg_P[8].xyz);
    float sg_d13 = sdQuaternionJulia(sg_p12, sg_P[9].xyz, sg_P[7].y, sg_P[7].z);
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
