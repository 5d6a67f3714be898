import { material } from '../types.js';

export const materialKind = material({
  id: 'mat.material',
  title: 'Material',
  category: 'material',
  doc: 'Gives its shape a colour and a mirror reflectivity.',
  source: "sdfgraph; reflectivity drives the paper's mirror reflection (section 3.5.2)",
  params: [
    { name: 'color', type: 'color', default: [0.8, 0.3, 0.2] },
    { name: 'reflectivity', type: 'float', default: 0, min: 0, max: 1, step: 0.01 },
  ],
  lib: [],
  glsl: (a) => `vec4(${a.color}, ${a.reflectivity})`,
  cpu: (a) => [a.color[0], a.color[1], a.color[2], a.reflectivity],
});
