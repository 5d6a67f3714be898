import { length } from '../../math/glslMath.js';
import { primitive } from '../types.js';

export const sphere = primitive({
  id: 'sdf.sphere',
  title: 'Sphere',
  category: 'primitives',
  doc: 'A sphere of the given radius centred on the origin.',
  source: 'Quilez, "Distance functions" (iquilezles.org/articles/distfunctions)',
  params: [{ name: 'radius', type: 'float', default: 0.65, min: 0.001, max: 100, step: 0.01 }],
  lib: ['sdSphere'],
  exact: true,
  lipschitz: () => 1,
  glsl: (p, a) => `sdSphere(${p}, ${a.radius})`,
  cpu: (p, a) => length(p) - a.radius,
  bounds: (a) => ({ center: [0, 0, 0], radius: a.radius }),
});
