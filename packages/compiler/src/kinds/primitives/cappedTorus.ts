import { length, length2, radians } from '../../math/glslMath.js';
import { polySinCos } from '../../math/trig.js';
import { primitive } from '../types.js';

export const cappedTorus = primitive({
  id: 'sdf.cappedTorus',
  title: 'Capped Torus',
  category: 'primitives',
  doc: 'An arc of a torus in the xy plane, centred on +y, with round ends.',
  source: 'Quilez, "Distance functions" (iquilezles.org/articles/distfunctions)',
  params: [
    {
      name: 'angle',
      type: 'float',
      default: 120,
      min: 0,
      max: 180,
      step: 1,
      doc: 'Half the arc, in degrees from +y (180 closes the ring)',
    },
    {
      name: 'majorRadius',
      type: 'float',
      default: 0.5,
      min: 0.001,
      max: 100,
      step: 0.01,
      doc: 'Radius of the arc (centre to tube centre)',
    },
    {
      name: 'minorRadius',
      type: 'float',
      default: 0.1,
      min: 0.001,
      max: 100,
      step: 0.01,
      doc: 'Radius of the tube; where the tube overlaps itself (above the major radius, or ends that touch) the inside distance is only a bound',
    },
  ],
  lib: ['sdCappedTorus', 'polySinCos'],
  // Exact outside for every size; inside too unless the tube overlaps itself (see minorRadius).
  exact: true,
  lipschitz: () => 1,
  glsl: (p, a) => `sdCappedTorus(${p}, polySinCos(radians(${a.angle})), ${a.majorRadius}, ${a.minorRadius})`,
  cpu: (p, a) => {
    const [sx, sy] = polySinCos(radians(a.angle));
    const ra = a.majorRadius;
    const x = Math.abs(p[0]);
    const d = sy * x > sx * p[1] ? length([x - ra * sx, p[1] - ra * sy, p[2]]) : length2(length2(x, p[1]) - ra, p[2]);
    return d - a.minorRadius;
  },
  bounds: (a) => ({ center: [0, 0, 0], radius: a.majorRadius + a.minorRadius }),
});
