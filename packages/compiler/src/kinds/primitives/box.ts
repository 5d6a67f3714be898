import { boxDistance, length } from '../../math/glslMath.js';
import { primitive } from '../types.js';

export const box = primitive({
  id: 'sdf.box',
  title: 'Box',
  category: 'primitives',
  doc: 'An axis-aligned box with the given half extents.',
  source: 'Quilez, "Distance functions" (iquilezles.org/articles/distfunctions)',
  params: [
    { name: 'size', type: 'vec3', default: [0.5, 0.5, 0.5], min: 0.001, max: 100, step: 0.01, doc: 'Half extents' },
  ],
  lib: ['sdBox'],
  exact: true,
  lipschitz: () => 1,
  glsl: (p, a) => `sdBox(${p}, ${a.size})`,
  cpu: (p, a) => boxDistance(p, a.size),
  bounds: (a) => ({ center: [0, 0, 0], radius: length(a.size) }),
});
