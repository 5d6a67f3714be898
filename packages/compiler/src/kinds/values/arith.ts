import { mix as glslMix } from '../../math/glslMath.js';
import { polySinCos } from '../../math/trig.js';
import { value } from '../types.js';

/*
 * Float arithmetic. Every float param is also an input port of the same name (the graph layer adds
 * them), so `add` is simply a node with params a and b. GLSL arguments may be repeated: they are
 * uniforms, literals or locals.
 */

const SOURCE = 'sdfgraph';
const num = <N extends string>(name: N, def: number, doc?: string) =>
  ({ name, type: 'float', default: def, min: -1000, max: 1000, step: 0.01, ...(doc ? { doc } : {}) }) as const;

export const add = value({
  id: 'value.add',
  title: 'Add',
  category: 'values',
  doc: 'Adds two numbers: a + b.',
  source: SOURCE,
  params: [num('a', 0), num('b', 0)],
  lib: [],
  output: 'float',
  glsl: (a) => `(${a.a} + ${a.b})`,
  cpu: (a) => a.a + a.b,
});

export const subtract = value({
  id: 'value.subtract',
  title: 'Subtract',
  category: 'values',
  doc: 'Subtracts b from a: a - b.',
  source: SOURCE,
  params: [num('a', 0), num('b', 0)],
  lib: [],
  output: 'float',
  glsl: (a) => `(${a.a} - ${a.b})`,
  cpu: (a) => a.a - a.b,
});

export const multiply = value({
  id: 'value.multiply',
  title: 'Multiply',
  category: 'values',
  doc: 'Multiplies two numbers: a * b.',
  source: SOURCE,
  params: [num('a', 1), num('b', 1)],
  lib: [],
  output: 'float',
  glsl: (a) => `(${a.a} * ${a.b})`,
  cpu: (a) => a.a * a.b,
});

export const sine = value({
  id: 'value.sin',
  title: 'Sine',
  category: 'values',
  doc: 'amplitude * sin(x * frequency + phase); drive x with Time for an oscillation.',
  source: SOURCE,
  params: [num('x', 0), num('frequency', 1, 'Radians per unit of x'), num('amplitude', 1), num('phase', 0, 'Radians')],
  // polySinCos, not the built-in sin, so the CPU can follow the GPU to 1e-7 (see domain/trig.ts).
  lib: ['polySinCos'],
  output: 'float',
  glsl: (a) => `(${a.amplitude} * polySinCos(${a.x} * ${a.frequency} + ${a.phase}).x)`,
  cpu: (a) => a.amplitude * polySinCos(a.x * a.frequency + a.phase)[0],
});

export const mix = value({
  id: 'value.mix',
  title: 'Mix',
  category: 'values',
  doc: 'Linear blend from a (t = 0) to b (t = 1), as GLSL mix.',
  source: 'GLSL ES 3.00 spec, mix (section 8.3)',
  params: [num('a', 0), num('b', 1), { name: 't', type: 'float', default: 0.5, min: 0, max: 1, step: 0.01 }],
  lib: [],
  output: 'float',
  glsl: (a) => `mix(${a.a}, ${a.b}, ${a.t})`,
  cpu: (a) => glslMix(a.a, a.b, a.t),
});

export const remap = value({
  id: 'value.remap',
  title: 'Remap',
  category: 'values',
  doc: 'Maps x linearly from [inMin, inMax] to [outMin, outMax] (not clamped; an empty input range gives outMin).',
  source: SOURCE,
  params: [num('x', 0), num('inMin', 0), num('inMax', 1), num('outMin', 0), num('outMax', 1)],
  lib: [],
  output: 'float',
  glsl: (a) =>
    `(${a.inMax} == ${a.inMin} ? ${a.outMin} : ${a.outMin} + (${a.x} - ${a.inMin}) * (${a.outMax} - ${a.outMin}) / (${a.inMax} - ${a.inMin}))`,
  cpu: (a) =>
    a.inMax === a.inMin ? a.outMin : a.outMin + ((a.x - a.inMin) * (a.outMax - a.outMin)) / (a.inMax - a.inMin),
});
