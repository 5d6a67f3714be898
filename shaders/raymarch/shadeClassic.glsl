// ---- Classic shading: central-difference normals, five AO samples, the paper's shadow steps ------

// Surface normal from the field's gradient by central differences, 6 evaluations, as ray marchers of
// the paper's time computed it (Quilez 2008, "Rendering worlds with two triangles"). xyz: unit normal;
// w: |grad f| from the same samples. One loop around one evaluation (see the fast sg_normal).
vec4 sg_normal(vec3 p, float h) {
  vec3 g = vec3(0.0);
  for (int i = SG_ZERO; i < 6; i++) {
    // +-x, +-y, +-z.
    vec3 axis = i < 2 ? vec3(1.0, 0.0, 0.0) : i < 4 ? vec3(0.0, 1.0, 0.0) : vec3(0.0, 0.0, 1.0);
    vec3 k = axis * (i == 0 || i == 2 || i == 4 ? 1.0 : -1.0);
    g += k * sg_map(p + k * h);
  }
  float len = length(g);
  return vec4(len > 0.0 ? g / len : vec3(0.0, 1.0, 0.0), len / (2.0 * h));
}

// Ambient occlusion, equation (3): ao = 1 - k * sum_{i=1..5} 2^-i (i*delta - f(p + n*i*delta)) (paper 3.5.4),
// all five samples, summed from the outermost in (the order the fast variant takes them).
float sg_ambientOcclusion(vec3 p, vec3 n) {
  float sum = 0.0;
  for (int j = SG_ZERO; j < 5; j++) {
    int i = 5 - j;
    float x = float(i) * sg_aoStep;
    sum += exp2(-float(i)) * (x - sg_map(p + n * x));
  }
  return clamp(1.0 - sg_aoStrength * sum, 0.0, 1.0);
}

// Soft shadow (paper 3.5.6; Quilez, "Soft shadows in raymarched SDFs", iquilezles.org/articles/rmshadows):
// 0 when the ray to the light hits something, else min over the march of k*f/t, with steps of 0.7 f
// clamped to [0.005, 0.5] that sample the penumbra finely. The light's k, and tmax where it is.
float sg_softShadow(vec3 ro, vec3 rd, float tmin, float tmax, float k) {
  // Seen from inside a solid (sg_fieldSign) the walls are lit as if they let the light in.
  if (sg_fieldSign < 0.0) return 1.0;
  // Once out of the bounding sphere (grown to reach ro) where k s / t >= res, nothing further can
  // lower res (see the fast sg_softShadow). With a ground plane the sphere holds the objects only.
  vec4 bound = sg_sceneBound;
  bound.w = max(bound.w, length(ro - bound.xyz));
#ifdef SG_GROUND
  bool bounded = false;
#else
  bool bounded = sg_sceneBound.w > 0.0;
#endif
  float res = 1.0;
  float t = tmin;
  if (t >= tmax) return 1.0;
  for (int i = SG_ZERO; i < SG_MAX_STEPS_CAP; i++) {
    if (i >= sg_shadowSteps) break;
    vec3 p = ro + rd * t;
    // Lazy culling (common.glsl) only where the value is past twice t / k: k f / t >= 2 cannot shade.
    sg_lazy = SG_LAZY_MARCH;
    sg_lazyFloor = 2.0 * t / k;
    float d = sg_map(p);
    sg_lazy = 1e20;
    res = min(res, k * d / t);
    if (res < 0.001 || t > tmax) break;
    if (bounded && k * (length(p - bound.xyz) - bound.w) >= res * t) break;
    t += clamp(d * SG_CLASSIC_STEP, 0.005, 0.5);
  }
  return clamp(res, 0.0, 1.0);
}
