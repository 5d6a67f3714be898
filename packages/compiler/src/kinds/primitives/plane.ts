import { dot, length } from '../../math/glslMath.js';
import { primitive } from '../types.js';

export const plane = primitive({
  id: 'sdf.plane',
  title: 'Plane',
  category: 'primitives',
  doc: 'An infinite plane; the solid side is opposite the normal (unbounded).',
  source: 'Quilez, "Distance functions" (iquilezles.org/articles/distfunctions)',
  params: [
    {
      name: 'normal',
      type: 'vec3',
      default: [0, 1, 0],
      min: -1,
      max: 1,
      step: 0.01,
      doc: 'Direction the plane faces (normalised for you)',
    },
    {
      name: 'offset',
      type: 'float',
      default: 0,
      min: -100,
      max: 100,
      step: 0.01,
      doc: 'Distance of the plane from the origin along the normal',
    },
  ],
  lib: ['sdPlane'],
  exact: true,
  lipschitz: () => 1,
  // sdPlane's h is Quilez's: the plane is dot(p, n) = -h, so the offset goes in negated.
  glsl: (p, a) => `sdPlane(${p}, ${a.normal}, -(${a.offset}))`,
  cpu: (p, a) => {
    const l = Math.max(length(a.normal), 1e-12);
    return dot(p, [a.normal[0] / l, a.normal[1] / l, a.normal[2] / l]) + -a.offset;
  },
  bounds: () => null,
});
