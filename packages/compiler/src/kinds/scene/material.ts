import { material } from '../types.js';

export const materialKind = material({
  id: 'mat.material',
  title: 'Material',
  category: 'material',
  doc: 'Gives its shape a colour, a mirror reflectivity, a roughness and metalness (PBR lighting) and a glow of its own.',
  source:
    "sdfgraph; reflectivity drives the paper's mirror reflection (section 3.5.2); roughness and metalness are the " +
    'metal/roughness parameters of Karis 2013, "Real Shading in Unreal Engine 4"',
  params: [
    { name: 'color', type: 'color', default: [0.8, 0.3, 0.2] },
    { name: 'reflectivity', type: 'float', default: 0, min: 0, max: 1, step: 0.01 },
    { name: 'roughness', type: 'float', default: 0.5, min: 0, max: 1, step: 0.01 },
    { name: 'metalness', type: 'float', default: 0, min: 0, max: 1, step: 0.01 },
    { name: 'emission', type: 'color', default: [0, 0, 0] },
    { name: 'emissionStrength', type: 'float', default: 0, min: 0, max: 20, step: 0.1 },
  ],
  lib: [],
  glsl: (a) =>
    `SgMaterial(${a.color}, ${a.reflectivity}, ${a.roughness}, ${a.metalness}, ${a.emission} * ${a.emissionStrength})`,
  cpu: (a) => [
    a.color[0],
    a.color[1],
    a.color[2],
    a.reflectivity,
    a.roughness,
    a.metalness,
    a.emission[0] * a.emissionStrength,
    a.emission[1] * a.emissionStrength,
    a.emission[2] * a.emissionStrength,
  ],
});
