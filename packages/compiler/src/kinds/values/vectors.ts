import type { Vec3 } from '@sdfgraph/graph';
import { add, mix as glslMix, mul, scale, sub } from '../../math/glslMath.js';
import { value } from '../types.js';

/** Builders and component-wise arithmetic for vec3 and colour values. */

const SOURCE = 'sdfgraph';
const num = <N extends string>(name: N, def: number) =>
  ({ name, type: 'float', default: def, min: -1000, max: 1000, step: 0.01 }) as const;
const vec = <N extends string>(name: N, def: number) => ({
  name,
  type: 'vec3' as const,
  default: [def, def, def] as Vec3,
  min: -1000,
  max: 1000,
  step: 0.01,
});

export const vec3 = value({
  id: 'value.vec3',
  title: 'Vector',
  category: 'values',
  doc: 'A vec3 from three numbers.',
  source: SOURCE,
  params: [num('x', 0), num('y', 0), num('z', 0)],
  lib: [],
  output: 'vec3',
  glsl: (a) => `vec3(${a.x}, ${a.y}, ${a.z})`,
  cpu: (a) => [a.x, a.y, a.z],
});

export const color = value({
  id: 'value.color',
  title: 'Colour',
  category: 'values',
  doc: 'A constant colour (linear RGB) to drive colour params.',
  source: SOURCE,
  params: [{ name: 'color', type: 'color', default: [0.8, 0.8, 0.8] }],
  lib: [],
  output: 'color',
  glsl: (a) => a.color,
  cpu: (a) => [a.color[0], a.color[1], a.color[2]],
});

export const addVec3 = value({
  id: 'value.addVec3',
  title: 'Add (vector)',
  category: 'values',
  doc: 'a + b, component-wise.',
  source: SOURCE,
  params: [vec('a', 0), vec('b', 0)],
  lib: [],
  output: 'vec3',
  glsl: (a) => `(${a.a} + ${a.b})`,
  cpu: (a) => add(a.a, a.b),
});

export const subtractVec3 = value({
  id: 'value.subtractVec3',
  title: 'Subtract (vector)',
  category: 'values',
  doc: 'a - b, component-wise.',
  source: SOURCE,
  params: [vec('a', 0), vec('b', 0)],
  lib: [],
  output: 'vec3',
  glsl: (a) => `(${a.a} - ${a.b})`,
  cpu: (a) => sub(a.a, a.b),
});

export const multiplyVec3 = value({
  id: 'value.multiplyVec3',
  title: 'Multiply (vector)',
  category: 'values',
  doc: 'a * b, component-wise.',
  source: SOURCE,
  params: [vec('a', 1), vec('b', 1)],
  lib: [],
  output: 'vec3',
  glsl: (a) => `(${a.a} * ${a.b})`,
  cpu: (a) => mul(a.a, a.b),
});

export const scaleVec3 = value({
  id: 'value.scaleVec3',
  title: 'Scale (vector)',
  category: 'values',
  doc: 'Scales a vector by a number: v * s.',
  source: SOURCE,
  params: [vec('v', 1), num('s', 1)],
  lib: [],
  output: 'vec3',
  glsl: (a) => `(${a.v} * ${a.s})`,
  cpu: (a) => scale(a.v, a.s),
});

export const mixVec3 = value({
  id: 'value.mixVec3',
  title: 'Mix (vector)',
  category: 'values',
  doc: 'Linear blend from vector a (t = 0) to b (t = 1).',
  source: 'GLSL ES 3.00 spec, mix (section 8.3)',
  params: [vec('a', 0), vec('b', 1), { name: 't', type: 'float', default: 0.5, min: 0, max: 1, step: 0.01 }],
  lib: [],
  output: 'vec3',
  glsl: (a) => `mix(${a.a}, ${a.b}, ${a.t})`,
  cpu: (a) => [glslMix(a.a[0], a.b[0], a.t), glslMix(a.a[1], a.b[1], a.t), glslMix(a.a[2], a.b[2], a.t)],
});

export const mixColor = value({
  id: 'value.mixColor',
  title: 'Mix (colour)',
  category: 'values',
  doc: 'Linear blend from colour a (t = 0) to b (t = 1).',
  source: 'GLSL ES 3.00 spec, mix (section 8.3)',
  params: [
    { name: 'a', type: 'color', default: [0, 0, 0] },
    { name: 'b', type: 'color', default: [1, 1, 1] },
    { name: 't', type: 'float', default: 0.5, min: 0, max: 1, step: 0.01 },
  ],
  lib: [],
  output: 'color',
  glsl: (a) => `mix(${a.a}, ${a.b}, ${a.t})`,
  cpu: (a) => [glslMix(a.a[0], a.b[0], a.t), glslMix(a.a[1], a.b[1], a.t), glslMix(a.a[2], a.b[2], a.t)],
});
