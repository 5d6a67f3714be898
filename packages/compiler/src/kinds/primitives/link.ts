import { length2 } from '../../math/glslMath.js';
import { primitive } from '../types.js';

export const link = primitive({
  id: 'sdf.link',
  title: 'Link',
  category: 'primitives',
  doc: 'A chain link: a torus in the xy plane stretched along y.',
  source: 'Quilez, "Distance functions" (iquilezles.org/articles/distfunctions)',
  params: [
    {
      name: 'halfLength',
      type: 'float',
      default: 0.3,
      min: 0,
      max: 100,
      step: 0.01,
      doc: 'Half the length of the straight sides',
    },
    {
      name: 'majorRadius',
      type: 'float',
      default: 0.3,
      min: 0.001,
      max: 100,
      step: 0.01,
      doc: 'Radius of the round ends (centre to tube centre)',
    },
    {
      name: 'minorRadius',
      type: 'float',
      default: 0.1,
      min: 0.001,
      max: 100,
      step: 0.01,
      doc: 'Radius of the tube; above the major radius the link overlaps itself and its inside distance is only a bound',
    },
  ],
  lib: ['sdLink'],
  // Exact outside for every size; inside too unless the tube overlaps itself (see minorRadius).
  exact: true,
  lipschitz: () => 1,
  glsl: (p, a) => `sdLink(${p}, ${a.halfLength}, ${a.majorRadius}, ${a.minorRadius})`,
  cpu: (p, a) => {
    const qy = Math.max(Math.abs(p[1]) - a.halfLength, 0);
    return length2(length2(p[0], qy) - a.majorRadius, p[2]) - a.minorRadius;
  },
  bounds: (a) => ({ center: [0, 0, 0], radius: a.halfLength + a.majorRadius + a.minorRadius }),
});
