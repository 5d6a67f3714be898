import { length2 } from '../../math/glslMath.js';
import { primitive } from '../types.js';

export const cylinder = primitive({
  id: 'sdf.cylinder',
  title: 'Cylinder',
  category: 'primitives',
  doc: 'An infinite cylinder along the y axis (unbounded; cap it with an intersection).',
  source: 'Quilez, "Distance functions" (iquilezles.org/articles/distfunctions)',
  params: [{ name: 'radius', type: 'float', default: 0.5, min: 0.001, max: 100, step: 0.01 }],
  lib: ['sdCylinder'],
  exact: true,
  lipschitz: () => 1,
  glsl: (p, a) => `sdCylinder(${p}, vec3(0.0, 0.0, ${a.radius}))`,
  cpu: (p, a) => length2(p[0], p[2]) - a.radius,
  bounds: () => null,
});
