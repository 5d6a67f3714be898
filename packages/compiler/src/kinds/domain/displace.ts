import type { Vec3 } from '@sdfgraph/graph';
import { grow } from '../../math/bounds.js';
import { scale } from '../../math/glslMath.js';
import { domain } from '../types.js';
import { VALUE_NOISE_MAX_GRADIENT, valueNoise3 } from './noise.js';
import { polySinCos } from '../../math/trig.js';

/** CPU twin of shaders/lib/domain/opDisplaceSine. */
export const opDisplaceSine = (d: number, p: Vec3, a: number, f: number): number =>
  d + a * polySinCos(f * p[0])[0] * polySinCos(f * p[1])[0] * polySinCos(f * p[2])[0];

const AMPLITUDE = {
  name: 'amplitude',
  type: 'float',
  default: 0.05,
  min: -10,
  max: 10,
  step: 0.001,
  doc: 'Largest displacement',
} as const;

export const displaceSine = domain({
  id: 'domain.displaceSine',
  title: 'Displace (sine)',
  category: 'domain',
  doc: 'Ripples its surface by amplitude * sin(fx) sin(fy) sin(fz).',
  source: 'Quilez, "Distance functions" (iquilezles.org/articles/distfunctions), opDisplace',
  params: [
    AMPLITUDE,
    { name: 'frequency', type: 'float', default: 10, min: 0, max: 1000, step: 0.1, doc: 'Radians per unit' },
  ],
  lib: ['opDisplaceSine'],
  exact: false,
  // |grad sin(fx)sin(fy)sin(fz)| <= f: its square is multilinear in the three sin^2 terms, so its
  // maximum sits at a corner of [0,1]^3, where it is at most 1. Tighter than the usual f * sqrt(3).
  lipschitz: (a) => 1 + Math.abs(a.amplitude * a.frequency),
  distance: {
    glsl: (d, p, a) => `opDisplaceSine(${d}, ${p}, ${a.amplitude}, ${a.frequency})`,
    cpu: (d, p, a) => opDisplaceSine(d, p, a.amplitude, a.frequency),
  },
  bounds: (child, a) => grow(child, a.amplitude),
});

export const displaceNoise = domain({
  id: 'domain.displaceNoise',
  title: 'Displace (noise)',
  category: 'domain',
  doc: 'Roughens its surface with 3D value noise of the given amplitude and frequency.',
  source:
    'Quilez, "Value noise derivatives" (iquilezles.org/articles/morenoise); hash: Gustavson & McEwan, webgl-noise permute()',
  params: [
    AMPLITUDE,
    { name: 'frequency', type: 'float', default: 4, min: 0, max: 1000, step: 0.1, doc: 'Lattice cells per unit' },
  ],
  lib: ['valueNoise3'],
  exact: false,
  lipschitz: (a) => 1 + Math.abs(a.amplitude * a.frequency) * VALUE_NOISE_MAX_GRADIENT,
  distance: {
    glsl: (d, p, a) => `(${d} + ${a.amplitude} * valueNoise3(${p} * ${a.frequency}))`,
    cpu: (d, p, a) => d + a.amplitude * valueNoise3(scale(p, a.frequency)),
  },
  // Noise lies in [-1, 1].
  bounds: (child, a) => grow(child, a.amplitude),
});
