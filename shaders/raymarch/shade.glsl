// ---- Shading both marches share: subsurface scattering, lighting, fog ------------------------------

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

// Local illumination, equation (1): I = k_a + I_L k_d (l.n) + I_L k_s (h.n)^n (paper 3.5.1), with the
// material colour on the ambient and diffuse terms, shadow on the direct terms and AO on the result.
vec3 sg_light(vec3 base, vec3 n, vec3 rd, float shadow, float ao) {
  vec3 l = normalize(sg_lightDir);
  vec3 hv = normalize(l - rd);
  float diff = max(dot(n, l), 0.0);
  float spec = diff > 0.0 ? pow(max(dot(n, hv), 0.0), max(sg_shininess, 1.0)) : 0.0;
  vec3 direct = sg_lightColor * shadow;
  vec3 c = base * (sg_ambient + direct * sg_diffuse * diff) + direct * sg_specular * spec;
  return c * ao;
}

// Fog, equation (2) generalised: the fraction of colour kept after distance x, e^(-density x) (paper 3.5.3).
float sg_fogKeep(float x) {
  return exp(-max(sg_fogDensity, 0.0) * x);
}
