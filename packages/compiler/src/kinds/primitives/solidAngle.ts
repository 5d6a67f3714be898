import { clamp, length2, radians, sign } from '../../math/glslMath.js';
import { polySinCos } from '../../math/trig.js';
import { primitive } from '../types.js';

export const solidAngle = primitive({
  id: 'sdf.solidAngle',
  title: 'Solid Angle',
  category: 'primitives',
  doc: 'The part of a ball within a cone around +y: a spherical sector.',
  source: 'Quilez, "Distance functions" (iquilezles.org/articles/distfunctions)',
  params: [
    {
      name: 'angle',
      type: 'float',
      default: 30,
      min: 0,
      max: 180,
      step: 1,
      doc: 'Half angle of the cone, in degrees from +y',
    },
    { name: 'radius', type: 'float', default: 1, min: 0.001, max: 100, step: 0.01, doc: 'Radius of the ball' },
  ],
  lib: ['sdSolidAngle', 'polySinCos'],
  exact: true,
  lipschitz: () => 1,
  glsl: (p, a) => `sdSolidAngle(${p}, polySinCos(radians(${a.angle})), ${a.radius})`,
  cpu: (p, a) => {
    const [cx, cy] = polySinCos(radians(a.angle));
    const qx = length2(p[0], p[2]);
    const qy = p[1];
    const l = length2(qx, qy) - a.radius;
    const t = clamp(qx * cx + qy * cy, 0, a.radius);
    const m = length2(qx - cx * t, qy - cy * t);
    return Math.max(l, m * sign(cy * qx - cx * qy));
  },
  bounds: (a) => ({ center: [0, 0, 0], radius: a.radius }),
});
