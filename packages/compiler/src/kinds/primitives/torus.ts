import { length2 } from '../../math/glslMath.js';
import { primitive } from '../types.js';

export const torus = primitive({
  id: 'sdf.torus',
  title: 'Torus',
  category: 'primitives',
  doc: 'A ring around the y axis, lying in the xz plane.',
  source: 'Quilez, "Distance functions" (iquilezles.org/articles/distfunctions)',
  params: [
    {
      name: 'majorRadius',
      type: 'float',
      default: 0.5,
      min: 0.001,
      max: 100,
      step: 0.01,
      doc: 'Radius of the ring (axis to tube centre)',
    },
    {
      name: 'minorRadius',
      type: 'float',
      default: 0.2,
      min: 0.001,
      max: 100,
      step: 0.01,
      doc: 'Radius of the tube; above the major radius the torus overlaps itself and its inside distance is only a bound',
    },
  ],
  lib: ['sdTorus'],
  // Exact outside for every size; inside too unless the tube overlaps itself (see minorRadius).
  exact: true,
  lipschitz: () => 1,
  glsl: (p, a) => `sdTorus(${p}, vec2(${a.majorRadius}, ${a.minorRadius}))`,
  cpu: (p, a) => length2(length2(p[0], p[2]) - a.majorRadius, p[1]) - a.minorRadius,
  bounds: (a) => ({ center: [0, 0, 0], radius: a.majorRadius + a.minorRadius }),
});
