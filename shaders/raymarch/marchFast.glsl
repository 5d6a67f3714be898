// ---- The fast march: local step factor, over-relaxation (README.md) -----------------------------

// The step constants of this sample, read from their uniforms once by sg_loadFast (sg_sample): a
// software rasterizer (SwiftShader) loads a uniform from its buffer, with a bounds check, at every
// read, which in the march loop cost a tenth of the frame (paper-menger, 250x200); a global is a
// plain load, and on a GPU the copy is free.
float sg_stepScale = 1.0;
float sg_stepLip = 1.0;
vec4 sg_slow = vec4(0.0);
float sg_relaxMax = 1.0;
int sg_stepLimit = 0;
void sg_loadFast() {
  sg_stepScale = clamp(sg_smoothing, 0.1, 1.0);
  sg_stepLip = sg_stepScale * sg_stepFactor;
  sg_slow = sg_slowBound;
  sg_relaxMax = clamp(sg_overRelax, 1.0, 2.0);
  sg_stepLimit = sg_maxSteps;
}

// How far a march may step from p where the field is d (d >= 0). Hart 1994: d / Lipschitz bound
// (sg_stepFactor for the whole scene) times the smoothing coefficient of paper 3.3.1 (1 = none). The
// parts whose bound exceeds 1 lie inside sg_slowBound, and the rest never overestimates, so
// min(d, distance to that sphere) is safe too: marches away from those parts take full steps
// (PackedUniforms.slowBound).
float sg_safeRadius(vec3 p, float d) {
  float outside = length(p - sg_slow.xyz) - sg_slow.w;
  return max(d * sg_stepLip, sg_stepScale * min(d, outside));
}

// The over-relaxation factor for the next step from the last two samples (Balint and Valasek 2018,
// "Accelerating Sphere Tracing"): if the surface ahead were a plane, the distance falls by `slope` per
// unit stepped, and a step of 2 r / (1 + slope) is the longest whose sphere still meets this one. The
// overlap test in the march catches surfaces that are not planes; sg_overRelax caps the factor.
float sg_relax(float radius, float prevRadius, float stepLength) {
  float slope = stepLength > 0.0 ? clamp((prevRadius - radius) / stepLength, 0.0, 1.0) : 1.0;
  return min(2.0 / (1.0 + slope), sg_relaxMax);
}

// The hit threshold at path length `path`: epsilon, or the cone's radius there where that is larger
// (Keinert et al. 2014, section 3.2). cone is the footprint of one pixel per unit distance (0: none).
float sg_threshold(float cone, float path) {
#if SG_CONE
  return max(sg_epsilon, cone * path);
#else
  return sg_epsilon;
#endif
}

// Sphere tracing (paper 3.3, Hart 1994) with over-relaxation and a pixel-footprint cone epsilon
// (Keinert et al. 2014, "Enhanced Sphere Tracing", Algorithm 2), the factor chosen per step by
// sg_relax. cone is the footprint of one pixel per unit distance; coneStart is the path length before
// ro (reflected rays keep the footprint the primary ray had).
// The loop holds only what every step needs: a software rasterizer (SwiftShader) runs the code of a
// loop's body at every step whether a branch takes it or not (a branch never taken that evaluates
// the scene made a loop a third slower), so the body has one evaluation and no rare paths. (A secant
// finish near the surface, probes as iterations of this loop, saved 4 % of the evaluations and cost
// a quarter of the frame.)
SgHit sg_march(vec3 ro, vec3 rd, float tmin, float tmax, float cone, float coneStart) {
  SgHit h = SgHit(tmax, false, 0.0, 1e10, 1e10, false);
  float tFar = tmax;

  // A ground plane split off by the compiler (SG_GROUND): the march samples only the objects
  // (sdObjects) and meets the plane where the ray crosses it, tPlane, so rays to open ground take no
  // steps closing in on it. Each step stops at tPlane: the plane lies exactly that far along the ray,
  // the objects at least their safe radius. A ray from below the plane marches the whole field.
  // (With a ground plane the scene's sphere holds the objects only, so it applies only when split.)
  bool split = false;
  vec4 ground = vec4(0.0, 1.0, 0.0, 0.0);
  float tPlane = 1e20;
#ifdef SG_GROUND
  ground = sceneGround();
  float side = dot(ro, ground.xyz) - ground.w;
  split = side > 0.0;
  if (split && dot(rd, ground.xyz) < 0.0) tPlane = side / -dot(rd, ground.xyz);
  bool bounded = split;
#else
  bool bounded = true;
#endif

  // The bounding sphere (paper 3.3.3) of everything marched, grown so that outside it every exact
  // field is farther than any hit threshold: nothing marched can be hit before its entry or after its
  // exit. With the bounds option (SG_BOUNDS) the march runs from the entry to the exit; without it, it
  // marches from tmin but lands a sample on the entry, tEnter, starts afresh there, and from then on
  // takes exactly the same samples: the option changes the cost, never the picture.
#if !SG_BOUNDS
  float tEnter = tmin;
  float tLeave = tmax;
#endif
  if (sg_sceneBound.w > 0.0 && bounded) {
    float margin = 4.0 * sg_threshold(cone, coneStart + length(ro - sg_sceneBound.xyz) + sg_sceneBound.w);
    vec2 b = sg_sphereHit(ro, rd, vec4(sg_sceneBound.xyz, sg_sceneBound.w + margin));
#if SG_BOUNDS
    float tEnter = max(tmin, b.x);
    float tLeave = min(tmax, b.y);
    if (b.y < tmin || b.x > tmax || tLeave < tEnter || tPlane <= tEnter) return sg_groundHit(h, ro, rd, tPlane, ground, tFar);
    tmin = tEnter;
    tmax = tLeave;
#else
    if (b.y < tmin || b.x > tmax) {
      tEnter = 1e20;
      tLeave = -1.0;
    } else {
      tEnter = max(tmin, b.x);
      tLeave = min(tmax, b.y);
    }
#endif
  }

  // A relaxed step that would end past the plane or the far limit (or, below, the bound's exit) is
  // taken plain: the march stops there, where no fallback could take the step back, and a plain step
  // skips nothing.
  float limit = min(tPlane, tmax);
  float t = tmin;
  float prevRadius = 0.0;
  float stepLength = 0.0;
  float sampleT = t;
  // Hit when |f| is under the threshold at t (Keinert et al. 2014, section 3.2); without the cone it
  // is the same at every step.
  float threshold = sg_threshold(cone, coneStart + t);
  sg_marchFloor = sg_marchFloorAt(threshold);
#if !SG_BOUNDS
  // Samples before tEnter do not count against sg_maxSteps (so both ways have the same budget inside).
  int outside = 0;
#endif
  for (int i = SG_ZERO; i < SG_MAX_STEPS_CAP; i++) {
#if SG_BOUNDS
    if (i >= sg_stepLimit) break;
#else
    if (i - outside >= sg_stepLimit) break;
#endif
    vec3 p = ro + rd * t;
#if SG_CONE
    threshold = sg_threshold(cone, coneStart + t);
    sg_marchFloor = sg_marchFloorAt(threshold);
#endif
    float d = sg_marchMap(p, split);
    h.steps += 1.0;
    h.d = d;
    sampleT = t;
    // A camera ray that starts inside a solid (the camera is in a shape): from here on the sample sees
    // the solid's complement (sg_fieldSign), so the march, the normal and every effect find its inner
    // walls. Any other ray that starts inside is a hit where it starts, as in the paper's loop
    // (f < epsilon): stepping back along the ray would march behind its start to no end.
    if (d < 0.0 && t <= tmin) {
      if (i == 0 && coneStart == 0.0) {
        sg_fieldSign = -sg_fieldSign;
        d = -d;
        h.d = d;
      } else {
        h.t = t;
        h.hit = true;
        return h;
      }
    }
    float radius = sg_safeRadius(p, abs(d));
#if SG_BOUNDS
    // Every sample lies in the bound (the march stops at its exit).
    bool inside = true;
#else
    bool inside = t >= tEnter && t <= tLeave;
    if (t < tEnter) outside++;
#endif
#if SG_GLOW
    if (inside) h.closest = min(h.closest, abs(d));
#endif
    // Keinert et al. 2014: this sphere and the last one no longer overlap, so the relaxed step may have
    // passed a surface: go back to where a plain step from the last sample lands and try again there.
    // (Only a relaxed step can fail this: a plain one is at most the last radius.)
    if (radius + prevRadius < stepLength) {
      t += prevRadius - stepLength;
      stepLength = prevRadius;
      continue;
    }
    if (inside && abs(d) < threshold) {
      h.t = t;
      h.hit = true;
      return h;
    }
    float omega = sg_relax(radius, prevRadius, stepLength);
#if SG_BOUNDS
    if (t + radius * omega > limit) omega = 1.0;
#else
    if (t + radius * omega > (tLeave >= t ? min(limit, tLeave) : limit)) omega = 1.0;
#endif
    stepLength = (d < 0.0 ? -radius : radius) * omega;
    prevRadius = radius;
    // The plane before the next sample (or before the entry): it is the hit.
    if (split && t + stepLength >= tPlane) return sg_groundHit(h, ro, rd, tPlane, ground, tFar);
#if !SG_BOUNDS
    if (t < tEnter && t + stepLength > tEnter) {
      // Land on the entry and start afresh, as the march with the bounds option starts there.
      t = tEnter;
      prevRadius = 0.0;
      stepLength = 0.0;
      continue;
    }
#endif
    t += stepLength;
    if (t > tmax) return sg_groundHit(h, ro, rd, tPlane, ground, tFar);
#if !SG_BOUNDS
    // Once past the exit, nothing more is inside: the march with the option has stopped here.
    if (t > tLeave) tLeave = -1.0;
#endif
  }
  // Out of steps inside the range (grazing rays): shade at the last sample; fog hides the error
  // (paper 3.5.3). Keinert's best-candidate pick is not used: a near miss early on the ray would be
  // shaded with the wrong object's material.
#if !SG_BOUNDS
  // A ray that ran out of steps outside the bound is a miss: nothing is there.
  if (sampleT < tEnter || sampleT > tLeave) return sg_groundHit(h, ro, rd, tPlane, ground, tFar);
#endif
  h.t = sampleT;
  h.hit = true;
  return h;
}
