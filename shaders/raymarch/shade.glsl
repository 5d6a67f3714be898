// ---- Shading both marches share: subsurface scattering, lights, sky, lighting models, fog ------------------------------

// Subsurface scattering (paper 3.5.5): like equation (3) but sampled along the ray, into the surface.
// Each sample compares f(p + rd*x) with the depth a solid half-space would have there, x*cos(theta):
// thick parts match it (nothing gets through), thin parts stay shallower and let light scatter out.
// The half-space normalisation is ours; without it grazing views of any large solid glow. d0 is the
// field at p (the march stops up to epsilon short of the surface), so depths count from the surface.
float sg_subsurface(vec3 p, vec3 rd, vec3 n, float d0) {
  float cosTheta = max(-dot(rd, n), 0.02);
  float sum = 0.0;
  float w = 0.5;
  for (int i = SG_ZERO + 1; i <= 5; i++) {
    float x = float(i) * sg_sssStep;
    sum += w * clamp(1.0 + (sg_map(p + rd * x) - d0) / (x * cosTheta), 0.0, 1.0);
    w *= 0.5;
  }
  return clamp(sg_sssStrength * sum, 0.0, 1.0);
}

// ---- Lights and sky -------------------------------------------------------------------------------

// A light seen from p: xyz the unit direction towards it, w how far a shadow ray may go (to a point
// light; sg_shadowMaxDist for a directional one). l is the light's first vec4 in sg_lights (uniforms.glsl);
// the caller indexes sg_lights with its loop index, as GLSL ES 1.00 allows (Appendix A).
vec4 sg_lightToward(vec4 l, vec3 p) {
  if (l.w > 0.5) return vec4(normalize(l.xyz - p), length(l.xyz - p));
  return vec4(normalize(l.xyz), sg_shadowMaxDist);
}

// What a light sends to p, shadow times colour and intensity, falling off with the square of the
// distance for a point light (the inverse-square law; a directional light is at infinity).
// l and c are the light's two vec4 in sg_lights.
vec3 sg_radiance(vec4 l, vec4 c, vec4 toward, float shadow) {
  return l.w > 0.5 ? c.rgb * (shadow / max(toward.w * toward.w, 1e-4)) : c.rgb * shadow;
}

#if SG_SKY
// The sky along direction d: horizon colour at the horizon to zenith colour overhead (square root:
// the zenith colour reaches down, as a clear sky's does), dimmer below the horizon.
vec3 sg_sky(vec3 d) {
  if (d.y < 0.0) return sg_skyHorizon * (1.0 + 0.5 * d.y);
  return mix(sg_skyHorizon, sg_skyZenith, sqrt(d.y));
}
#endif

// What a ray that hits nothing sees: the sky, or the flat background.
vec3 sg_missColour(vec3 rd) {
#if SG_SKY
  return sg_sky(rd);
#else
  return sg_background;
#endif
}

// The ambient light arriving at a surface facing n: with a sky, the sky's colour between n and the
// zenith (a hemisphere light), else white; scaled by k_a.
vec3 sg_ambientLight(vec3 n) {
#if SG_SKY
  return sg_ambient * sg_sky(normalize(n + vec3(0.0, 1.0, 0.0)));
#else
  return vec3(sg_ambient);
#endif
}

#if SG_PBR
// ---- Physically based lighting: metal/roughness (Karis 2013, "Real Shading in Unreal Engine 4") ---

// Reflectance at normal incidence: 4 % for dielectrics, the colour for metals (Karis 2013).
vec3 sg_f0(SgMaterial m) {
  return mix(vec3(0.04), m.color, clamp(m.metalness, 0.0, 1.0));
}

// Schlick's approximation of Fresnel reflectance (Schlick 1994, "An inexpensive BRDF model").
vec3 sg_fresnel(vec3 f0, float cosTheta) {
  float x = 1.0 - clamp(cosTheta, 0.0, 1.0);
  float x2 = x * x;
  return f0 + (1.0 - f0) * (x2 * x2 * x);
}

// One light's share: Cook-Torrance specular D G F / (4 (n.l) (n.v)) with the GGX distribution (Walter et
// al. 2007, "Microfacet models for refraction") and Smith-Schlick masking, k = (r + 1)^2 / 8 (Karis
// 2013), plus Lambert diffuse weighted by (1 - F)(1 - metalness), so that what the specular lobe
// reflects is not also diffused (energy conservation). Light units: intensity 1 lights a white
// matte surface that faces it to white (radiance times pi, so the Lambert term needs no 1 / pi).
void sg_addLight(inout vec3 diffSum, inout vec3 specSum, SgMaterial m, vec3 n, vec3 rd, vec3 l, vec3 radiance) {
  float nl = dot(n, l);
  if (nl <= 0.0) return;
  vec3 v = -rd;
  vec3 hv = normalize(l + v);
  float nv = max(dot(n, v), 1e-3);
  float nh = max(dot(n, hv), 0.0);
  float r = clamp(m.roughness, 0.03, 1.0);
  float a2 = r * r * r * r;
  float dd = nh * nh * (a2 - 1.0) + 1.0;
  float ggx = a2 / (3.14159265 * dd * dd);
  float k = (r + 1.0) * (r + 1.0) / 8.0;
  float g = nl / (nl * (1.0 - k) + k) * (nv / (nv * (1.0 - k) + k));
  vec3 f = sg_fresnel(sg_f0(m), dot(v, hv));
  vec3 kd = (1.0 - f) * (1.0 - clamp(m.metalness, 0.0, 1.0));
  diffSum += kd * m.color * radiance * nl;
  specSum += 3.14159265 * ggx * g * f / (4.0 * nv) * radiance;
}

// The environment's specular reflectance integrated over the lobe, Karis's analytic fit (Karis 2014,
// "Physically based shading on mobile"): scale and bias of f0.
vec2 sg_envBrdf(float roughness, float nv) {
  vec4 r = roughness * vec4(-1.0, -0.0275, -0.572, 0.022) + vec4(1.0, 0.0425, 1.04, -0.04);
  float a = min(r.x * r.x, exp2(-9.28 * nv)) * r.x + r.y;
  return vec2(-1.04, 1.04) * a + r.zw;
}

#if SG_SKY
// The environment along d for reflections: the sky above the horizon; below it, where a real scene has
// ground (not marched, to stay cheap), a neutral grey as bright as the horizon (Rec. 709 luminance),
// so that a metal's lower half shows its own colour rather than the sky's blue.
vec3 sg_envSky(vec3 d) {
  if (d.y >= 0.0) return sg_sky(d);
  return vec3(dot(sg_skyHorizon, vec3(0.2126, 0.7152, 0.0722)));
}
#endif

// The environment a glossy surface reflects towards the eye, by the reflected direction d: the sky
// (sg_envSky) or the background, at full strength as a mirror shows it, blurring with roughness r
// towards the average around n (the split-sum idea of Karis 2013: a prefiltered environment, here the
// average of the sky above n and the ground below it standing in for the blur).
vec3 sg_environment(vec3 d, vec3 n, float r) {
#if SG_SKY
  vec3 sharp = sg_envSky(normalize(mix(d, n, r * r)));
  vec3 blurred = mix(sg_envSky(vec3(0.0, -1.0, 0.0)), sg_sky(normalize(n + vec3(0.0, 1.0, 0.0))), 0.5 + 0.5 * n.y);
  return mix(sharp, blurred, r);
#else
  return sg_background;
#endif
}

// The lit surface: ambient diffuse and the environment's specular reflection (split sum: the
// environment times Karis's fit, which is what gives a metal its colour when no light hits it), both
// occluded by AO, plus the lights' sums and the material's own emission. The part of the reflection
// that the traced mirror ray (sg_reflectance) takes over is left out here, so it is not counted twice.
vec3 sg_surfaceColour(SgMaterial m, vec3 n, vec3 rd, vec3 diffSum, vec3 specSum, float ao) {
  float nv = max(dot(n, -rd), 1e-3);
  float r = clamp(m.roughness, 0.0, 1.0);
  vec3 f0 = sg_f0(m);
  vec2 ab = sg_envBrdf(r, nv);
  vec3 kd = (1.0 - sg_fresnel(f0, nv)) * (1.0 - clamp(m.metalness, 0.0, 1.0));
  float gloss = 1.0 - r;
  float traced = clamp(m.reflectivity, 0.0, 1.0) * gloss * gloss;
  vec3 glossy = (1.0 - traced) * (f0 * ab.x + ab.y) * sg_environment(reflect(rd, n), n, r);
  vec3 ambient = kd * m.color * sg_ambientLight(n) + glossy;
  return ambient * ao + diffSum + specSum + m.emission;
}

// Tone mapping for the physically based model, where lights and emission can exceed 1: each channel
// stays exactly as it is below a knee (the sky, most lit surfaces) and above it follows Reinhard's
// x / (1 + x) (Reinhard et al. 2002, "Photographic tone reproduction") towards 1, so bright areas keep
// their shading instead of clipping flat. Per channel, so that a red light changes only red.
vec3 sg_toneMap(vec3 c) {
  const float knee = 0.8;
  vec3 x = max(c - knee, 0.0) / (1.0 - knee);
  return min(c, vec3(knee)) + (1.0 - knee) * x / (1.0 + x);
}

// How much of the mirror reflection (paper 3.5.2) a surface shows: its reflectivity, fading as it
// roughens (a blur-free stand-in for a glossy lobe), tinted by a metal's colour.
vec3 sg_reflectance(SgMaterial m) {
  float gloss = 1.0 - clamp(m.roughness, 0.0, 1.0);
  return clamp(m.reflectivity, 0.0, 1.0) * gloss * gloss * mix(vec3(1.0), m.color, clamp(m.metalness, 0.0, 1.0));
}
#else
// ---- Classic lighting: equation (1), I = k_a + I_L k_d (l.n) + I_L k_s (h.n)^n (paper 3.5.1) ----------

// One light's diffuse and specular terms, added to the sums (the material colour multiplies the
// diffuse sum with the ambient term in sg_surfaceColour).
void sg_addLight(inout vec3 diffSum, inout vec3 specSum, SgMaterial m, vec3 n, vec3 rd, vec3 l, vec3 radiance) {
  vec3 hv = normalize(l - rd);
  float diff = max(dot(n, l), 0.0);
  float spec = diff > 0.0 ? pow(max(dot(n, hv), 0.0), max(sg_shininess, 1.0)) : 0.0;
  diffSum += radiance * sg_diffuse * diff;
  specSum += radiance * sg_specular * spec;
}

// Equation (1) summed over the lights, with the material colour on the ambient and diffuse terms,
// shadows in the lights' radiance and AO on the result; plus the material's own emission.
vec3 sg_surfaceColour(SgMaterial m, vec3 n, vec3 rd, vec3 diffSum, vec3 specSum, float ao) {
  vec3 c = m.color * (sg_ambientLight(n) + diffSum) + specSum;
  return c * ao + m.emission;
}

// How much of the mirror reflection (paper 3.5.2) a surface shows: its reflectivity.
vec3 sg_reflectance(SgMaterial m) {
  return vec3(clamp(m.reflectivity, 0.0, 1.0));
}
#endif

// Fog, equation (2) generalised: the fraction of colour kept after distance x, e^(-density x) (paper 3.5.3).
float sg_fogKeep(float x) {
  return exp(-max(sg_fogDensity, 0.0) * x);
}
