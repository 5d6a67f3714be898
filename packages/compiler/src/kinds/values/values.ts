import { value } from '../types.js';

export const number = value({
  id: 'value.number',
  title: 'Number',
  category: 'values',
  doc: 'A constant number to drive float params.',
  source: 'sdfgraph',
  params: [{ name: 'value', type: 'float', default: 1, min: -1000, max: 1000, step: 0.01 }],
  lib: [],
  output: 'float',
  glsl: (a) => a.value,
  cpu: (a) => a.value,
});

export const time = value({
  id: 'value.time',
  title: 'Time',
  category: 'values',
  doc: 'Seconds since the animation started, times a speed.',
  source: "sdfgraph (the paper's animation, section 4)",
  params: [{ name: 'speed', type: 'float', default: 1, min: -100, max: 100, step: 0.01 }],
  lib: [],
  output: 'float',
  usesTime: true,
  glsl: (a) => `(sg_time * ${a.speed})`,
  cpu: (a, ctx) => ctx.time * a.speed,
});
