// ---- The fast march: local step factor, over-relaxation, secant finish (README.md) ----------------

// How far a march may step from p where the field is d (d >= 0). Hart 1994: d / Lipschitz bound
// (sg_stepFactor for the whole scene) times the smoothing coefficient of paper 3.3.1 (1 = none). The
// parts whose bound exceeds 1 lie inside sg_slowBound, and the rest never overestimates, so
// min(d, distance to that sphere) is safe too: marches away from those parts take full steps
// (PackedUniforms.slowBound).
float sg_safeRadius(vec3 p, float d) {
  float s = clamp(sg_smoothing, 0.1, 1.0);
  float outside = length(p - sg_slowBound.xyz) - sg_slowBound.w;
  return s * max(d * sg_stepFactor, min(d, outside));
}

// The over-relaxation factor for the next step from the last two samples (Balint and Valasek 2018,
// "Accelerating Sphere Tracing"): if the surface ahead were a plane, the distance falls by `slope` per
// unit stepped, and a step of 2 r / (1 + slope) is the longest whose sphere still meets this one. The
// overlap test in the march catches surfaces that are not planes; sg_overRelax caps the factor.
float sg_relax(float radius, float prevRadius, float stepLength) {
  float slope = stepLength > 0.0 ? clamp((prevRadius - radius) / stepLength, 0.0, 1.0) : 1.0;
  return min(2.0 / (1.0 + slope), clamp(sg_overRelax, 1.0, 2.0));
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
SgHit sg_march(vec3 ro, vec3 rd, float tmin, float tmax, float cone, float coneStart) {
  SgHit h = SgHit(tmax, false, 0.0, 1e10, 1e10);
  bool relax = sg_overRelax > 1.0;
  bool secant = true;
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

  float t = tmin;
  float prevRadius = 0.0;
  float prevD = 1e10;
  float stepLength = 0.0;
  float sampleT = t;
  float threshold = sg_epsilon;
  // The last approach (below) probes the field between march samples. Its probes are iterations of
  // this loop, so that the loop holds one evaluation of the scene: every call of sg_marchMap is a copy
  // of the scene in the compiled program, and a software rasterizer (SwiftShader) runs a loop whose
  // body holds three copies about a third slower per step even where no probe is taken. probe: 0 for
  // a march sample, k for the k-th probe; probes do not count against sg_maxSteps (at most 4 a march).
  int probe = 0;
  int probes = 0;
  float tq = t;
  float ta = t;
  float ga = 0.0;
  float tb = t;
  float fb = 0.0;
  float gb = 0.0;
  float marchD = 0.0;
  float marchRadius = 0.0;
#if SG_BOUNDS
  for (int i = SG_ZERO; i < SG_MAX_STEPS_CAP + 4; i++) {
    if (probe == 0 && i - probes >= sg_maxSteps) break;
#else
  // Samples before tEnter do not count against sg_maxSteps (so both ways have the same budget inside).
  int outside = 0;
  for (int i = SG_ZERO; i < SG_MAX_STEPS_CAP + 4; i++) {
    if (probe == 0 && i - probes - outside >= sg_maxSteps) break;
#endif
    vec3 p = ro + rd * (probe > 0 ? tq : t);
    if (probe == 0) {
      // Hit when |f| is under the threshold at t (Keinert et al. 2014, section 3.2).
      threshold = sg_threshold(cone, coneStart + t);
      sg_marchFloor = sg_marchFloorAt(threshold);
    }
    float d = sg_marchMap(p, split);
    h.steps += 1.0;
    float radius = 0.0;
    if (probe > 0) {
      // A probe of the last approach: a sample outside the surface within the threshold is the hit;
      // else the bracket [ta, tb] shrinks (Illinois: the end that stays has its value halved).
      probes++;
      if (d >= 0.0 && d < sg_threshold(cone, coneStart + tq)) {
        h.t = tq;
        h.d = d;
        h.hit = true;
        return h;
      }
      if (probe == 1) {
        fb = d;
        gb = d;
      } else if (d < 0.0) {
        tb = tq;
        fb = d;
        gb = d;
        ga *= 0.5;
      } else {
        ta = tq;
        ga = d;
        gb *= 0.5;
      }
      if (fb <= 0.0 && probe < 4) {
        tq = ta + (tb - ta) * ga / (ga - gb);
        probe++;
        continue;
      }
      // Discarded: the march goes on from the sample the probes started at, as if they had not been made.
      probe = 0;
      secant = false;
      d = marchD;
      radius = marchRadius;
    } else {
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
      radius = sg_safeRadius(p, abs(d));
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
      if (relax && radius + prevRadius < stepLength) {
        t += prevRadius - stepLength;
        stepLength = prevRadius;
        if (t > tmax) return sg_groundHit(h, ro, rd, tPlane, ground, tFar);
        continue;
      }
      if (inside && abs(d) < threshold) {
        h.t = t;
        h.hit = true;
        return h;
      }
      // The last approach, where sphere tracing closes in on a surface by a constant factor per step
      // (slowly for grazing rays): a secant step to where the last two samples say f is 0, then regula
      // falsi while the probe lands inside (the Illinois variant: Dowell and Jarratt 1971), up to 4
      // probes. Only a sample outside the surface and within the threshold is a hit (inside, f can touch
      // 0 where two solids share a face, with no surface there); a probe that lands outside (the ray is
      // passing a silhouette, or the surface curves away) or does not converge is discarded, and the
      // march goes on from t as if it had not been made: no miss becomes a hit. Not where the field may
      // overestimate (inside sg_slowBound: fractal estimates), whose slope says little.
      if (secant && inside && d > 0.0 && d < 16.0 * threshold && prevD > d && stepLength > 0.0 && length(p - sg_slowBound.xyz) > sg_slowBound.w) {
        float jump = d * stepLength / (prevD - d);
#if SG_BOUNDS
        if (jump < 8.0 * d && t + jump <= min(tmax, tPlane)) {
#else
        if (jump < 8.0 * d && t + jump <= min(tLeave, tPlane)) {
#endif
          // f(ta) > 0 > fb once bracketing; ga and gb are the values the chord uses.
          ta = t;
          ga = d;
          tb = t + jump;
          tq = tb;
          probe = 1;
          marchD = d;
          marchRadius = radius;
          continue;
        }
      }
    }
    float omega = relax ? sg_relax(radius, prevRadius, stepLength) : 1.0;
    // A relaxed step that would end past the plane, the bound's exit or the far limit is taken plain:
    // the march stops there, where no fallback could take the step back, and a plain step skips nothing.
    float limit = min(tPlane, tmax);
#if !SG_BOUNDS
    if (tLeave >= t) limit = min(limit, tLeave);
#endif
    if (t + radius * omega > limit) omega = 1.0;
    stepLength = (d < 0.0 ? -radius : radius) * omega;
    prevRadius = radius;
    prevD = d;
    // The plane before the next sample (or before the entry): it is the hit.
    if (split && t + stepLength >= tPlane) return sg_groundHit(h, ro, rd, tPlane, ground, tFar);
#if !SG_BOUNDS
    if (t < tEnter && t + stepLength > tEnter) {
      // Land on the entry and start afresh, as the march with the bounds option starts there.
      t = tEnter;
      prevRadius = 0.0;
      prevD = 1e10;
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
