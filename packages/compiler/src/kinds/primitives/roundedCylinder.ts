import { length2 } from '../../math/glslMath.js';
import { primitive } from '../types.js';

export const roundedCylinder = primitive({
  id: 'sdf.roundedCylinder',
  title: 'Rounded Cylinder',
  category: 'primitives',
  doc: 'A cylinder along the y axis with rounded rims; the rounding stays inside the given size.',
  source: 'Quilez, "Distance functions" (iquilezles.org/articles/distfunctions)',
  params: [
    { name: 'radius', type: 'float', default: 0.5, min: 0.001, max: 100, step: 0.01, doc: 'Outer radius' },
    {
      name: 'rounding',
      type: 'float',
      default: 0.1,
      min: 0,
      max: 100,
      step: 0.01,
      doc: 'Rim radius (at most the radius and the half height)',
    },
    {
      name: 'halfHeight',
      type: 'float',
      default: 0.5,
      min: 0.001,
      max: 100,
      step: 0.01,
      doc: 'Outer half height along y',
    },
  ],
  lib: ['sdRoundedCylinder'],
  exact: true,
  lipschitz: () => 1,
  glsl: (p, a) => `sdRoundedCylinder(${p}, ${a.radius}, ${a.rounding}, ${a.halfHeight})`,
  cpu: (p, a) => {
    const rb = Math.min(a.rounding, Math.min(a.radius, a.halfHeight));
    const dx = length2(p[0], p[2]) - a.radius + rb;
    const dy = Math.abs(p[1]) - a.halfHeight + rb;
    return Math.min(Math.max(dx, dy), 0) + length2(Math.max(dx, 0), Math.max(dy, 0)) - rb;
  },
  bounds: (a) => ({ center: [0, 0, 0], radius: length2(a.radius, a.halfHeight) }),
});
