// ---- Fast shading: tetrahedral normals, AO that stops early, the empty ball, relaxed soft shadows --

// Surface normal from the field's gradient. xyz: unit normal; w: |grad f| estimated from the same samples.
// The tetrahedron technique: 4 evaluations at the corners k of a tetrahedron, sum k f(p + h k) = 4 h
// grad f up to second-order terms (Quilez, "Normals for an SDF", iquilezles.org/articles/normalsSDF):
// central-difference accuracy for two thirds of their cost. One loop around one evaluation (each
// call of sg_map is a copy of the scene in the compiled program; a loop from SG_ZERO is not unrolled).
vec4 sg_normal(vec3 p, float h) {
  vec3 g = vec3(0.0);
  for (int i = SG_ZERO; i < 4; i++) {
    // The corners (1,-1,-1), (-1,-1,1), (-1,1,-1), (1,1,1).
    vec3 k = vec3(i == 0 || i == 3 ? 1.0 : -1.0, i >= 2 ? 1.0 : -1.0, i == 1 || i == 3 ? 1.0 : -1.0);
    g += k * sg_map(p + k * h);
  }
  float len = length(g);
  return vec4(len > 0.0 ? g / len : vec3(0.0, 1.0, 0.0), len / (4.0 * h));
}

// The normal where a march hit: on the split-off ground plane (sg_groundHit) the plane's, which is
// the field's gradient there, four evaluations fewer for every ground pixel (as a shader written by
// hand does it); elsewhere sg_normal's.
vec3 sg_surfaceNormal(vec3 p, float h, SgHit hit) {
#ifdef SG_GROUND
  if (hit.ground) return sg_fieldSign * sceneGround().xyz;
#endif
  return sg_normal(p, h).xyz;
}

// The field at p + R n, R = 5 delta (the outermost AO sample): a ball of its safe radius around that
// point holds no surface, which lets AO stop early and the soft shadow and the reflected ray skip
// their start. A ball is vec2(R, field at p + R n).
float sg_normalBall(vec3 p, vec3 n) {
  return sg_map(p + n * (5.0 * sg_aoStep));
}

// Ambient occlusion, equation (3): ao = 1 - k * sum_{i=1..5} 2^-i (i*delta - f(p + n*i*delta)) (paper 3.5.4),
// the samples taken from the outermost in, `outer` = f(p + 5 delta n) given by the caller
// (sg_normalBall). It stops once the rest cannot matter: f changes by at most L per unit (L = 1 /
// sg_stepFactor), so after sample j every inner term is at most 2^-i (x_i - f_j + L (x_j - x_i)); when
// k times their sum is under half a level of 8-bit colour they are left out. The result is the same.
float sg_ambientOcclusion(vec3 p, vec3 n, float outer) {
  float lip = 1.0 / max(sg_stepFactor, 1e-3);
  float fj = outer;
  float xj = 5.0 * sg_aoStep;
  float sum = (xj - fj) / 32.0;
  // w = 2^-i, doubled per sample instead of exp2 (a polynomial in a software rasterizer).
  float w = 1.0 / 16.0;
  for (int j = SG_ZERO; j < 4; j++) {
    float i = float(4 - j);
    // Sums over the inner samples m = 1..i of 2^-m and of 2^-m x_m.
    float wi = 1.0 - w;
    float wx = sg_aoStep * (2.0 - (i + 2.0) * w);
    if (sg_aoStrength * ((lip * xj - fj) * wi + (1.0 - lip) * wx) < 0.002) break;
    float x = i * sg_aoStep;
    fj = sg_map(p + n * x);
    xj = x;
    sum += w * (x - fj);
    w *= 2.0;
  }
  return clamp(1.0 - sg_aoStrength * sum, 0.0, 1.0);
}

// How far a ray from ro (lift above the surface point along n) runs inside the empty ball: nothing can
// be hit there, so a reflected ray's march starts at its exit.
float sg_ballExit(vec3 ro, vec3 rd, float lift, vec3 n, vec2 ball) {
  float a = ball.x - lift;
  float rho = sg_safeRadius(ro + n * a, max(ball.y, 0.0));
  if (a <= 0.0 || rho < a) return 0.0;
  float b = a * dot(rd, n);
  return 0.999 * (b + sqrt(max(b * b - a * a + rho * rho, 0.0)));
}

// Where a soft-shadow march may start. The ray from ro (tmin above the surface point along n) starts
// inside the empty ball, centre c = ro + (R - tmin) n, radius rho: there the distance to the surface
// is at least rho - |ro + t rd - c|. While k times that is at least t, the samples of the march could
// not lower its result below 1, so the march starts where they become equal: k (rho - s(t)) = t,
// s(t)^2 = t^2 - 2 t A cos + A^2 (A = R - tmin), a quadratic in t whose larger root this is (the
// difference is concave in t and >= 0 at t = 0).
float sg_shadowSkip(vec3 ro, vec3 rd, float tmin, float k, vec3 n, vec2 ball) {
  float a = ball.x - tmin;
  float rho = sg_safeRadius(ro + n * a, max(ball.y, 0.0));
  float cosPhi = dot(rd, n);
  if (a <= 0.0 || rho < a || cosPhi * k <= 1.0) return tmin;
  float ik = 1.0 / k;
  float qa = 1.0 - ik * ik;
  float qb = a * cosPhi - rho * ik;
  float disc = qb * qb - qa * (a * a - rho * rho);
  return max(tmin, 0.999 * (qb + sqrt(max(disc, 0.0))) / qa);
}

// Soft shadow (paper 3.5.6; Quilez, "Soft shadows in raymarched SDFs", iquilezles.org/articles/rmshadows):
// 0 when the ray to the light hits something, else min over the march of k*f/t. Large k gives hard
// shadows. Safe steps (sg_safeRadius), with the closest approach between two samples estimated where
// their spheres cross (Aaltonen's improvement, same article), so that full steps keep the penumbra.
// Where the ray is far from everything (k f / t well above 1) the step is over-relaxed as in sg_march,
// and kept only if the two spheres overlap (no occluder skipped) and prove k * distance / t >= 1 all
// along the step (the penumbra cannot have been missed); otherwise the march goes back to the plain step.
// The light's k, and tmax where it is (sg_lightToward).
float sg_softShadow(vec3 ro, vec3 rd, float tmin, float tmax, float k, vec3 n, vec2 ball) {
  // Seen from inside a solid (sg_fieldSign, sg_march) the walls are lit as if they let the light in:
  // inside a closed solid every shadow ray is blocked, and the view would be ambient only.
  if (sg_fieldSign < 0.0) return 1.0;
  // In a bounded scene every surface lies in the bounding sphere; grown to reach ro (lifted off the
  // surface, so it may sit just outside), it still does. Outside that sphere k f / t is at least k s / t,
  // s the distance to the sphere, and s / t only grows along a ray that starts inside it (s is convex in
  // t and s(0) <= 0); so once k s / t >= res nothing further can lower res (with or without the bounds
  // option). With a ground plane the sphere holds the objects only: the plane's share, k (side + s t) / t
  // for a ray leaving it at slope s, only falls along the ray, to its value at tmax, which must clear res too.
  vec4 bound = sg_sceneBound;
  bool bounded = bound.w > 0.0;
  bound.w = max(bound.w, length(ro - bound.xyz));
  float groundFloor = 1e20;
#ifdef SG_GROUND
  vec4 ground = sceneGround();
  float rise = dot(rd, ground.xyz);
  groundFloor = k * ((dot(ro, ground.xyz) - ground.w) / tmax + rise);
  bounded = bounded && rise > 0.0;
#endif
  bool relax = sg_overRelax > 1.0;
  float res = 1.0;
  float t = max(tmin, sg_shadowSkip(ro, rd, tmin, k, n, ball));
  if (t >= tmax) return 1.0;
  float prev = 0.0;
  float prevRadius = 0.0;
  float step = 0.0;
  bool relaxed = false;
  for (int i = SG_ZERO; i < SG_MAX_STEPS_CAP; i++) {
    if (i >= sg_shadowSteps) break;
    vec3 p = ro + rd * t;
    // Lazy culling (common.glsl) only where the value is past twice t / k: k f / t >= 2 cannot shade.
    sg_lazy = SG_LAZY_MARCH;
    sg_lazyFloor = 2.0 * t / k;
    float d = sg_map(p);
    sg_lazy = 1e20;
    float radius = sg_safeRadius(p, max(d, 0.0));
    // A relaxed step is kept only if the lowest the distance can be between the two samples (where
    // their spheres cross) still gives k * distance / t >= 1; else back to the plain step's end.
    if (relaxed && k * 0.5 * (radius + prevRadius - step) < t) {
      res = min(res, k * d / t);
      if (res < 0.001) break;
      t += prevRadius - step;
      step = prevRadius;
      relaxed = false;
      continue;
    }
    // y: how far back along the ray from p the two spheres cross; the ray passed `side` from the surface there.
    float y = step > 0.0 ? (d * d - prev * prev + step * step) / (2.0 * step) : -1.0;
    if (y > 0.0 && y < min(d, step)) res = min(res, k * sqrt(d * d - y * y) / (t - y));
    else res = min(res, k * d / t);
    // Early exit: fully shadowed, past the light range, or out of the bound where nothing can shade.
    if (res < 0.001 || t > tmax) break;
    if (bounded && k * (length(p - bound.xyz) - bound.w) >= res * t && groundFloor >= res) break;
    relaxed = relax && k * radius > 2.0 * t;
    step = max(radius * (relaxed ? sg_relax(radius, prevRadius, step) : 1.0), 0.005);
    prevRadius = radius;
    prev = d;
    t += step;
  }
  return clamp(res, 0.0, 1.0);
}
