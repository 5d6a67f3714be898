import { add, length, maxComp, minComp, sub, vabs, vmax } from '../../math/glslMath.js';
import { primitive } from '../types.js';

export const roundBox = primitive({
  id: 'sdf.roundBox',
  title: 'Round Box',
  category: 'primitives',
  doc: 'An axis-aligned box with rounded edges; the rounding stays inside the given half extents.',
  source: 'Quilez, "Distance functions" (iquilezles.org/articles/distfunctions)',
  params: [
    {
      name: 'size',
      type: 'vec3',
      default: [0.5, 0.5, 0.5],
      min: 0.001,
      max: 100,
      step: 0.01,
      doc: 'Outer half extents',
    },
    {
      name: 'radius',
      type: 'float',
      default: 0.1,
      min: 0,
      max: 100,
      step: 0.01,
      doc: 'Edge radius (at most the smallest half extent)',
    },
  ],
  lib: ['sdRoundBox'],
  exact: true,
  lipschitz: () => 1,
  glsl: (p, a) => `sdRoundBox(${p}, ${a.size}, ${a.radius})`,
  cpu: (p, a) => {
    const r = Math.min(a.radius, minComp(a.size));
    const q = add(sub(vabs(p), a.size), [r, r, r]);
    return length(vmax(q, 0)) + Math.min(maxComp(q), 0) - r;
  },
  bounds: (a) => ({ center: [0, 0, 0], radius: length(a.size) }),
});
