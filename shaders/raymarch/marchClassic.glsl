// ---- The classic march: the paper's loop exactly (paper 3.3) --------------------------------------

// The hit threshold: the paper's fixed epsilon (no cone; the argument is there for the callers,
// which pass 0).
float sg_threshold(float cone, float path) {
  return SG_CLASSIC_EPSILON;
}

// Sphere tracing as the paper has it (paper 3.3, Hart 1994): steps of 0.7 f (paper 3.3.1), a fixed
// epsilon of 0.001, no cone, no over-relaxation, and the scene's one bounding sphere (paper 3.3.3).
// path is the length of the path before ro (0 for the camera ray).
SgHit sg_march(vec3 ro, vec3 rd, float tmin, float tmax, float path) {
  SgHit h = SgHit(tmax, false, 0.0, 1e10, 1e10, false);
  float tFar = tmax;

  // A ground plane split off by the compiler (SG_GROUND) is met by ray intersection (tPlane) only
  // with the bounding volume on, as the paper's march does; a ray from below the plane marches the
  // whole field. With a ground plane the scene's sphere holds the objects only, so it applies only
  // when the plane is split off.
  bool split = false;
  vec4 ground = vec4(0.0, 1.0, 0.0, 0.0);
  float tPlane = 1e20;
#ifdef SG_GROUND
  ground = sceneGround();
  float side = dot(ro, ground.xyz) - ground.w;
#if SG_BOUNDS
  split = side > 0.0 && sg_sceneBound.w > 0.0;
#endif
  if (split && dot(rd, ground.xyz) < 0.0) tPlane = side / -dot(rd, ground.xyz);
  bool bounded = split;
#else
  bool bounded = true;
#endif

  // The bounding sphere, grown by four epsilons so that nothing can be hit before tEnter or after
  // tLeave. With the bounds option (SG_BOUNDS) the march starts at tEnter and stops at tLeave;
  // without it, it marches from tmin but lands a sample on tEnter and from then on takes exactly the
  // same samples (README.md, "The bounding sphere").
  float tEnter = tmin;
  float tLeave = tmax;
  if (sg_sceneBound.w > 0.0 && bounded) {
    vec2 b = sg_sphereHit(ro, rd, vec4(sg_sceneBound.xyz, sg_sceneBound.w + 4.0 * SG_CLASSIC_EPSILON));
    if (b.y < tmin || b.x > tmax) {
      tEnter = 1e20;
      tLeave = -1.0;
    } else {
      tEnter = max(tmin, b.x);
      tLeave = min(tmax, b.y);
    }
#if SG_BOUNDS
    if (tLeave < tEnter || tPlane <= tEnter) return sg_groundHit(h, ro, rd, tPlane, ground, tFar);
    tmin = tEnter;
    tmax = tLeave;
#endif
  }

  sg_marchFloor = sg_marchFloorAt(SG_CLASSIC_EPSILON);
  float t = tmin;
  float sampleT = t;
  // Samples before tEnter do not count against sg_maxSteps (so both ways have the same budget inside).
  int outside = 0;
  for (int i = SG_ZERO; i < SG_MAX_STEPS_CAP; i++) {
    if (i - outside >= sg_maxSteps) break;
    float d = sg_marchMap(ro + rd * t, split);
    h.steps += 1.0;
    h.d = d;
    sampleT = t;
    // A camera ray that starts inside a solid sees its complement from here on (sg_fieldSign, as in
    // the fast march); any other ray that starts inside is a hit where it starts (f < epsilon).
    if (d < 0.0 && t <= tmin) {
      if (i == 0 && path == 0.0) {
        sg_fieldSign = -sg_fieldSign;
        d = -d;
        h.d = d;
      } else {
        h.t = t;
        h.hit = true;
        return h;
      }
    }
    bool inside = t >= tEnter && t <= tLeave;
    if (!inside) {
      if (t < tEnter) outside++;
    }
#if SG_GLOW
    else {
      h.closest = min(h.closest, abs(d));
    }
#endif
    if (inside && abs(d) < SG_CLASSIC_EPSILON) {
      h.t = t;
      h.hit = true;
      return h;
    }
    float radius = SG_CLASSIC_STEP * abs(d);
    float stepLength = d < 0.0 ? -radius : radius;
    if (split && t + stepLength >= tPlane) return sg_groundHit(h, ro, rd, tPlane, ground, tFar);
    if (t < tEnter && t + stepLength > tEnter) {
      // Land on the entry, as the march with the bounds option starts there.
      t = tEnter;
      continue;
    }
    t += stepLength;
    if (t > tmax) return sg_groundHit(h, ro, rd, tPlane, ground, tFar);
    if (t > tLeave) tLeave = -1.0;
  }
  // Out of steps inside the range: shade at the last sample; outside the bound it is a miss.
  if (sampleT < tEnter || sampleT > tLeave) return sg_groundHit(h, ro, rd, tPlane, ground, tFar);
  h.t = sampleT;
  h.hit = true;
  return h;
}
