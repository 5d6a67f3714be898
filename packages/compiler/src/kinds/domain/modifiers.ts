import { grow } from '../../math/bounds.js';
import { domain } from '../types.js';

export const round = domain({
  id: 'domain.round',
  title: 'Round',
  category: 'domain',
  doc: 'Inflates its shape by r, rounding its edges.',
  source: 'Quilez, "Distance functions" (iquilezles.org/articles/distfunctions), opRound',
  params: [{ name: 'r', type: 'float', default: 0.1, min: 0, max: 10, step: 0.01, doc: 'Rounding radius' }],
  lib: [],
  // An offset of an exact distance is exact.
  exact: true,
  lipschitz: () => 1,
  distance: { glsl: (d, _p, a) => `(${d} - ${a.r})`, cpu: (d, _p, a) => d - a.r },
  bounds: (child, a) => grow(child, a.r),
});

export const onion = domain({
  id: 'domain.onion',
  title: 'Onion',
  category: 'domain',
  doc: 'Turns its shape into a shell of the given thickness on each side of its surface.',
  source: 'Quilez, "Distance functions" (iquilezles.org/articles/distfunctions), opOnion',
  params: [
    { name: 'thickness', type: 'float', default: 0.05, min: 0, max: 10, step: 0.001, doc: 'Half the shell thickness' },
  ],
  lib: [],
  exact: true,
  lipschitz: () => 1,
  distance: { glsl: (d, _p, a) => `(abs(${d}) - ${a.thickness})`, cpu: (d, _p, a) => Math.abs(d) - a.thickness },
  bounds: (child, a) => grow(child, a.thickness),
});
