// ---- Template helpers: evaluation counter, hashing, camera, colour ramps --------------------------

// Lazy culling, as the compiled scene declares it (packages/compiler/src/compile.ts), for scene code
// written without it: a nearest-first culling loop of the scene's outer union may take a group's
// bound for the group's distance where that bound exceeds both sg_lazyFloor and sg_lazy times the
// group's size (a lower bound on the distance, good for a step, not for a normal). 1e20: exact.
#ifndef SG_LAZY
#define SG_LAZY
float sg_lazy = 1e20;
float sg_lazyFloor = 0.0;
#endif

// Distance evaluations of this pixel (SG_COUNT_EVALS: the benchmark's count, main.glsl).
float sg_evals = 0.0;
// -1 while a camera sample starts inside a solid (sg_march): the sample then sees the complement.
float sg_fieldSign = 1.0;
// The scene's distance as the template sees it: every evaluation of the template goes through here
// (or sg_marchMap), so that countEvals is exact.
float sg_map(vec3 p) {
#ifdef SG_COUNT_EVALS
  sg_evals += 1.0;
#endif
  return sg_fieldSign * sdScene(p);
}

// Hash without sine (Dave Hoskins, shadertoy.com/view/4djSRW): stable across GPUs, GLSL ES 1.00 safe.
float sg_hashScalar(vec2 p) {
  vec3 p3 = fract(vec3(p.xyx) * 0.1031);
  p3 += dot(p3, p3.yzx + 33.33);
  return fract((p3.x + p3.y) * p3.z);
}
vec2 sg_hashPair(vec2 p) {
  vec3 p3 = fract(vec3(p.xyx) * vec3(0.1031, 0.1030, 0.0973));
  p3 += dot(p3, p3.yzx + 33.33);
  return fract((p3.xx + p3.yz) * p3.zy);
}

// R2 low-discrepancy sequence (Roberts 2018, "The unreasonable effectiveness of quasirandom sequences").
vec2 sg_sequenceR(float n) {
  return fract(vec2(0.5) + n * vec2(0.7548776662, 0.5698402910));
}

// Uniform unit square -> unit disk, concentric mapping (Shirley and Chiu 1997, "A low distortion map").
vec2 sg_concentricDisk(vec2 u) {
  vec2 a = 2.0 * u - 1.0;
  if (a.x == 0.0 && a.y == 0.0) return vec2(0.0);
  float r;
  float phi;
  if (abs(a.x) > abs(a.y)) {
    r = a.x;
    phi = 0.78539816 * (a.y / a.x);
  } else {
    r = a.y;
    phi = 1.57079633 - 0.78539816 * (a.x / a.y);
  }
  return r * vec2(cos(phi), sin(phi));
}

// Ray-sphere intersection distances (near, far); (-1, -1) on a miss. Quilez, "Intersectors"
// (iquilezles.org/articles/intersectors).
vec2 sg_sphereHit(vec3 ro, vec3 rd, vec4 sph) {
  vec3 oc = ro - sph.xyz;
  float b = dot(oc, rd);
  float c = dot(oc, oc) - sph.w * sph.w;
  float h = b * b - c;
  if (h < 0.0) return vec2(-1.0);
  h = sqrt(h);
  return vec2(-b - h, -b + h);
}

// Heat map for steps mode: blue -> cyan -> green -> yellow -> red over 0..1 (values above 1 turn white).
vec3 sg_heat(float x) {
  if (x > 1.0) return vec3(1.0);
  x = clamp(x, 0.0, 1.0);
  vec3 c = clamp(vec3(4.0 * x - 2.0, 2.0 - abs(4.0 * x - 2.0), 2.0 - 4.0 * x), 0.0, 1.0);
  return mix(vec3(0.05, 0.05, 0.3), c, smoothstep(0.0, 0.1, x));
}

// Distance quality ramp for | |grad f| - 1 |: green (exact) -> yellow (0.25) -> red (>= 1).
vec3 sg_qualityRamp(float e) {
  e = clamp(e, 0.0, 1.0);
  vec3 a = mix(vec3(0.1, 0.75, 0.2), vec3(1.0, 0.9, 0.1), smoothstep(0.0, 0.25, e));
  return mix(a, vec3(0.9, 0.1, 0.1), smoothstep(0.25, 1.0, e));
}
