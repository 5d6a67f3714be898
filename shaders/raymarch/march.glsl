// ---- Sphere tracing: what both marches share (marchFast.glsl, marchClassic.glsl) -----------------

// The paper's fixed values for the classic march (paper 3.3.1: "settled at 0.7").
#define SG_CLASSIC_STEP 0.7
#define SG_CLASSIC_EPSILON 0.001

// Result of one march: t is the hit distance (or the far limit on a miss), d the field value there;
// ground: the hit is on the split-off ground plane (sg_groundHit), whose normal is known.
struct SgHit {
  float t;
  bool hit;
  float steps;
  float closest;
  float d;
  bool ground;
};

// The hit on the ground plane at tPlane (its field there, ~0, from the plane's equation), or the miss
// h when that is past the far limit (always when no plane was split off: tPlane is then 1e20).
SgHit sg_groundHit(SgHit h, vec3 ro, vec3 rd, float tPlane, vec4 ground, float tFar) {
  if (tPlane > tFar) return h;
  h.t = tPlane;
  h.d = dot(ro + rd * tPlane, ground.xyz) - ground.w;
  h.hit = true;
  h.ground = true;
  return h;
}

// Lazy culling while marching (common.glsl): a group of shapes more than half its size away, and
// farther than sg_marchFloor, counts as its bound's distance, a lower bound on the field there; the
// march then steps to the group's bound instead of evaluating what it holds. sg_march sets the floor
// to 16 hit thresholds (a margin far above the threshold that ends a march), so every value that may
// end the march is exact; with glow on, to at least 8 glow radii too, where the glow (main.glsl,
// exp(-closest / radius)) is under 0.04 % and a lower closest distance cannot show.
const float SG_LAZY_MARCH = 0.5;
float sg_marchFloor = 0.0;

// The field a march samples: the objects alone where the ground plane is met by ray intersection
// (split, see sg_march), else the whole scene, as min(objects, plane): the same value as sdScene
// (whose union takes the same minimum), with one copy of the objects' code at each call site instead
// of sdObjects' and sdScene's. Counted like sg_map, as one evaluation of the scene.
float sg_marchMap(vec3 p, bool split) {
  sg_lazy = SG_LAZY_MARCH;
  sg_lazyFloor = sg_marchFloor;
#ifdef SG_GROUND
#ifdef SG_COUNT_EVALS
  sg_evals += 1.0;
#endif
  float d = sdObjects(p);
  d = sg_fieldSign * (split ? d : min(d, sdGroundPlane(p)));
#else
  float d = sg_map(p);
#endif
  sg_lazy = 1e20;
  return d;
}

// The floor of lazy culling at a march sample whose hit threshold is `threshold` (see SG_LAZY_MARCH).
float sg_marchFloorAt(float threshold) {
#if SG_GLOW
  return max(16.0 * threshold, 8.0 * sg_glowRadius);
#else
  return 16.0 * threshold;
#endif
}
