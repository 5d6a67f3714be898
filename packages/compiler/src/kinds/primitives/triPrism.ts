import { length2 } from '../../math/glslMath.js';
import { primitive } from '../types.js';

export const triPrism = primitive({
  id: 'sdf.triPrism',
  title: 'Tri Prism',
  category: 'primitives',
  doc: 'A prism along the z axis with an equilateral triangle section, apex towards +y (a bound, not exact).',
  source: 'Quilez, "Distance functions" (iquilezles.org/articles/distfunctions)',
  params: [
    {
      name: 'radius',
      type: 'float',
      default: 0.5,
      min: 0.001,
      max: 100,
      step: 0.01,
      doc: 'Distance from the axis to each corner',
    },
    {
      name: 'halfLength',
      type: 'float',
      default: 0.5,
      min: 0.001,
      max: 100,
      step: 0.01,
      doc: 'Half the length along z',
    },
  ],
  lib: ['sdTriPrism'],
  // A max of plane distances: exact inside and off the faces, an underestimate off the edges and corners.
  exact: false,
  // Each plane's normal (0.866025, 0.5) has length just under 1, so their max changes no faster than 1.
  lipschitz: () => 1,
  glsl: (p, a) => `sdTriPrism(${p}, vec2(${a.radius}, ${a.halfLength}))`,
  cpu: (p, a) => {
    const qx = Math.abs(p[0]);
    const qz = Math.abs(p[2]);
    return Math.max(qz - a.halfLength, Math.max(qx * 0.866025 + p[1] * 0.5, -p[1]) - a.radius * 0.5);
  },
  // The rounded 0.866025 puts the lower corners a hair beyond `radius`; the margin covers it.
  bounds: (a) => ({ center: [0, 0, 0], radius: length2(a.radius, a.halfLength) * 1.0001 }),
});
