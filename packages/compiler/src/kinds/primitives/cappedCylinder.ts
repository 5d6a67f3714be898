import { length2 } from '../../math/glslMath.js';
import { primitive } from '../types.js';

export const cappedCylinder = primitive({
  id: 'sdf.cappedCylinder',
  title: 'Capped Cylinder',
  category: 'primitives',
  doc: 'A solid cylinder along the y axis with flat ends.',
  source: 'Quilez, "Distance functions" (iquilezles.org/articles/distfunctions)',
  params: [
    {
      name: 'halfHeight',
      type: 'float',
      default: 0.5,
      min: 0.001,
      max: 100,
      step: 0.01,
      doc: 'Half the height along y',
    },
    { name: 'radius', type: 'float', default: 0.5, min: 0.001, max: 100, step: 0.01 },
  ],
  lib: ['sdCappedCylinder'],
  exact: true,
  lipschitz: () => 1,
  glsl: (p, a) => `sdCappedCylinder(${p}, ${a.halfHeight}, ${a.radius})`,
  cpu: (p, a) => {
    const dx = length2(p[0], p[2]) - a.radius;
    const dy = Math.abs(p[1]) - a.halfHeight;
    return Math.min(Math.max(dx, dy), 0) + length2(Math.max(dx, 0), Math.max(dy, 0));
  },
  bounds: (a) => ({ center: [0, 0, 0], radius: length2(a.halfHeight, a.radius) }),
});
