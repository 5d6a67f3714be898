// ---- Per pixel: camera ray, render modes, reflection bounces, supersampling, output ----------------

#if SG_MODE != 0
// Depth, steps, normals or distance quality of the camera ray (paper 3.3.2): depth is proportional to
// the distance from the camera, steps is the march count (a heat map).
vec3 sg_view(vec3 ro, vec3 rd, float cone) {
#if SG_CLASSIC
  SgHit h = sg_march(ro, rd, 0.0, sg_maxDist, 0.0);
#else
  SgHit h = sg_march(ro, rd, 0.0, sg_maxDist, cone, 0.0);
#endif
#if SG_MODE == 1
  return vec3(h.hit ? clamp(h.t / sg_depthRange, 0.0, 1.0) : 1.0);
#elif SG_MODE == 2
  return sg_heat(h.steps / max(sg_stepsRange, 1.0));
#elif SG_MODE == 3
  if (!h.hit) return vec3(0.0);
  return sg_normal(ro + rd * h.t, max(0.5 * sg_threshold(cone, h.t), 1e-4)).xyz * 0.5 + 0.5;
#else
  if (!h.hit) return sg_background * 0.5;
  // | |grad f| - 1 |: 0 where f is an exact distance.
  float grad = sg_normal(ro + rd * h.t, max(0.5 * sg_threshold(cone, h.t), 1e-4)).w;
  return sg_qualityRamp(abs(grad - 1.0));
#endif
}
#endif

#if SG_MODE == 0
// Colour: shade, then follow mirror reflections (paper 3.5.2). acc gathers colour, thr is the
// fraction of the pixel still to be filled by later segments (fog and reflectance both take a share;
// per channel, as a metal tints what it reflects).
// The camera ray is the loop's first segment, so that the shader holds one march and one normal:
// every call of sg_map is a copy of the whole scene in the compiled program, and loops from SG_ZERO
// stay loops (a driver unrolling them copies their calls again).
vec3 sg_colour(vec3 ro, vec3 rd, float cone) {
  vec3 acc = vec3(0.0);
  vec3 thr = vec3(1.0);
  float path = 0.0;
  float reflStart = 0.0;
  for (int b = SG_ZERO; b < SG_REFLECTION_BOUNCES + 1; b++) {
#if SG_CLASSIC
    SgHit h = sg_march(ro, rd, reflStart, sg_maxDist, path);
#else
    SgHit h = sg_march(ro, rd, reflStart, sg_maxDist, cone, path);
#endif
    if (!h.hit) {
      vec3 bg = sg_missColour(rd);
#if SG_GLOW
      // Glow from near misses of the primary ray: brighter the closer the ray passed the surface.
      if (b == 0) bg += sg_glowColor * sg_glowStrength * exp(-h.closest / max(sg_glowRadius, 1e-4));
#endif
      acc += thr * bg;
      break;
    }
    path += h.t;
    vec3 p = ro + rd * h.t;
    float hitEps = sg_threshold(cone, path);
#if SG_CLASSIC
    vec3 n = sg_normal(p, max(0.5 * hitEps, 1e-4)).xyz;
#else
    vec3 n = sg_surfaceNormal(p, max(0.5 * hitEps, 1e-4), h);
#endif
    float lift = max(4.0 * hitEps, 0.002);
#if SG_CLASSIC
    float d0 = h.d;
    SgMaterial mat = sceneMaterial(p);
#if SG_AO
    float ao = sg_ambientOcclusion(p, n);
#endif
#else
    // The cone stops the march up to hitEps off the surface; shading from there would lighten AO and
    // shift shadows, so step back onto the surface along the normal (the field's safe radius, no
    // evaluation). (At most hitEps: a march that ran out of steps stays where it stopped.)
    float onto = min(sg_safeRadius(p, abs(h.d)), hitEps);
    if (h.d < 0.0) onto = -onto;
    p -= n * onto;
    float d0 = h.d - onto;
    SgMaterial mat = sceneMaterial(p);
    // One evaluation along the normal (AO's outermost sample) finds an empty ball that AO, the soft
    // shadow and the reflected ray use to stop early or start late (sg_normalBall).
#if SG_AO || SG_SHADOWS
    float outer = sg_normalBall(p, n);
#else
    float outer = b < SG_REFLECTION_BOUNCES ? sg_normalBall(p, n) : 0.0;
#endif
    vec2 ball = vec2(5.0 * sg_aoStep, outer);
#if SG_AO
    float ao = sg_ambientOcclusion(p, n, outer);
#endif
#endif
#if !SG_AO
    float ao = 1.0;
#endif
    // Each light's share, in its own soft shadow (a light with softness 0 casts none). One loop
    // around one shadow march, so that the program holds one copy of its scene evaluation.
    vec3 diffSum = vec3(0.0);
    vec3 specSum = vec3(0.0);
    for (int i = SG_ZERO; i < SG_LIGHTS; i++) {
      vec4 light = sg_lights[2 * i];
      vec4 colour = sg_lights[2 * i + 1];
      vec4 toward = sg_lightToward(light, p);
      float shadow = 1.0;
#if SG_SHADOWS
      float k = colour.w;
#if SG_CLASSIC
      if (k > 0.0) shadow = sg_softShadow(p + n * lift, toward.xyz, lift, toward.w, k);
#else
      // Facing away from the light, the shadow multiplies nothing (no diffuse or specular there).
      if (k > 0.0 && dot(n, toward.xyz) > 0.0)
        shadow = sg_softShadow(p + n * lift, toward.xyz, lift, toward.w, k, n, ball);
#endif
#endif
      sg_addLight(diffSum, specSum, mat, n, rd, toward.xyz, sg_radiance(light, colour, toward, shadow));
    }
    vec3 c = sg_surfaceColour(mat, n, rd, diffSum, specSum, ao);
#if SG_SSS
    c += sg_sssColor * sg_lights[1].rgb * sg_subsurface(p, rd, n, d0);
#endif
#if SG_FOG
    float keep = sg_fogKeep(h.t);
    acc += thr * (1.0 - keep) * sg_fogColor;
    thr *= keep;
#endif
    vec3 refl = b < SG_REFLECTION_BOUNCES ? sg_reflectance(mat) : vec3(0.0);
    acc += thr * (1.0 - refl) * c;
    thr *= refl;
    if (max(thr.r, max(thr.g, thr.b)) < 0.002) break;
#if SG_REFLECTION_BOUNCES > 0
    ro = p + n * lift;
    rd = reflect(rd, n);
#if !SG_CLASSIC
    reflStart = sg_ballExit(ro, rd, lift, n, ball);
#endif
#endif
  }
  return acc;
}
#endif

// One camera sample at pixel position px (in pixels), lens sample lens in [0,1)^2 (depth of field
// only); returns the colour of the current mode (linear; gamma is applied per pixel).
vec3 sg_sample(vec2 px, vec2 lens) {
  sg_fieldSign = 1.0;
#if !SG_CLASSIC
  sg_loadFast();
#endif
  // Pinhole camera from eye, target and up (paper 3.3: a ray from the camera through the pixel).
  vec3 fw = normalize(sg_target - sg_eye);
  vec3 right = normalize(cross(fw, sg_up));
  vec3 up = cross(right, fw);
  float tanHalf = tan(radians(sg_fov) * 0.5);
  vec2 uv = (2.0 * px - sg_resolution) / sg_resolution.y;
  vec3 ro = sg_eye;
  vec3 rd = normalize(fw + tanHalf * (uv.x * right + uv.y * up));
#if SG_DOF
  // Thin lens: sample the aperture disk, aim at the point where the pinhole ray meets the focus plane
  // (Cook et al. 1984, "Distributed ray tracing").
  float fd = sg_focusDist > 0.0 ? sg_focusDist : length(sg_target - sg_eye);
  vec3 focal = ro + rd * (fd / dot(rd, fw));
  vec2 l = sg_aperture * sg_concentricDisk(lens);
  ro = sg_eye + right * l.x + up * l.y;
  rd = normalize(focal - ro);
#endif
#if SG_CONE
  // Half a pixel's footprint per unit distance (Keinert et al. 2014, section 3.2).
  float cone = tanHalf / sg_resolution.y;
#else
  float cone = 0.0;
#endif
#if SG_MODE == 0
  return sg_colour(ro, rd, cone);
#else
  return sg_view(ro, rd, cone);
#endif
}

// The pixel: SG_AA_GRID^2 supersamples on a grid; from frame 1 on, the grid is jittered by an R2
// sequence and the lens samples rotate per pixel (Cranley-Patterson), so that accumulated frames
// converge to a clean image.
vec4 sg_pixel(vec2 fragCoord) {
  vec2 jitter = sg_frame > 0.0 ? sg_sequenceR(sg_frame) - 0.5 : vec2(0.0);
#if SG_DOF
  vec2 rotation = sg_hashPair(fragCoord + 17.0 * fract(sg_frame * 0.618034));
#endif
  vec3 sum = vec3(0.0);
  for (int sy = SG_ZERO; sy < SG_AA_GRID; sy++) {
    for (int sx = SG_ZERO; sx < SG_AA_GRID; sx++) {
      vec2 offset = (vec2(float(sx), float(sy)) + 0.5 + jitter) / float(SG_AA_GRID) - 0.5;
#if SG_DOF
      float index = float(sy * SG_AA_GRID + sx);
      vec2 lens = fract(sg_sequenceR(sg_frame * float(SG_AA_GRID * SG_AA_GRID) + index) + rotation);
#else
      vec2 lens = vec2(0.0);
#endif
      sum += sg_sample(fragCoord + offset, lens);
    }
  }
  vec3 c = sum / float(SG_AA_GRID * SG_AA_GRID);
#if SG_MODE == 0
#if SG_PBR
  c = sg_toneMap(max(c, vec3(0.0)));
#endif
  c = pow(max(c, vec3(0.0)), vec3(1.0 / max(sg_gamma, 0.1)));
#endif
#ifdef SG_COUNT_EVALS
  // Exact evaluation count for the benchmark: count = R + 256 G + 65536 B (bytes). A scene that
  // defines SG_COUNT_PRIMITIVES counts its primitive evaluations in sg_primEvals instead (the
  // benchmark's scaling scenes, packages/cli/src/bench/instrument.ts).
#ifdef SG_COUNT_PRIMITIVES
  float e = sg_primEvals;
#else
  float e = sg_evals;
#endif
  return vec4(mod(e, 256.0), mod(floor(e / 256.0), 256.0), floor(e / 65536.0), 255.0) / 255.0;
#else
  return vec4(c, 1.0);
#endif
}

#ifdef SG_SHADERTOY
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  fragColor = sg_pixel(fragCoord);
}
#else
void main() {
  SG_FRAG_COLOR = sg_pixel(gl_FragCoord.xy);
}
#endif
