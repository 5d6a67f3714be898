/**
 * The scene code's material type, which `sceneMaterial(p)` returns and the ray-march template shades
 * with (shaders/raymarch/shade.glsl). Its fields are MaterialValue's (kinds/types.ts) in order; the
 * default is the material of shapes without a Material node (DEFAULT_MATERIAL on the CPU).
 */
export const MATERIAL_HEAD: readonly string[] = [
  'struct SgMaterial {',
  '  vec3 color;',
  '  float reflectivity;',
  '  float roughness;',
  '  float metalness;',
  '  vec3 emission;',
  '};',
  'const SgMaterial sg_defaultMaterial = SgMaterial(vec3(0.8, 0.8, 0.8), 0.0, 0.5, 0.0, vec3(0.0));',
  // Smooth combines blend materials by their weight, every field alike (mix is per component).
  'SgMaterial sg_mixMaterial(SgMaterial a, SgMaterial b, float t) {',
  '  return SgMaterial(mix(a.color, b.color, t), mix(a.reflectivity, b.reflectivity, t), mix(a.roughness, b.roughness, t),',
  '    mix(a.metalness, b.metalness, t), mix(a.emission, b.emission, t));',
  '}',
];
