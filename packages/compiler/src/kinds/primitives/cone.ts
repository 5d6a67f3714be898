import { clamp, length2, radians, sign } from '../../math/glslMath.js';
import { polySinCos } from '../../math/trig.js';
import { primitive } from '../types.js';

export const cone = primitive({
  id: 'sdf.cone',
  title: 'Cone',
  category: 'primitives',
  doc: 'A solid cone with its tip at the origin, opening downwards to a flat base.',
  source: 'Quilez, "Distance functions" (iquilezles.org/articles/distfunctions)',
  params: [
    {
      name: 'angle',
      type: 'float',
      default: 30,
      min: 1,
      max: 89,
      step: 1,
      doc: 'Half angle at the tip, in degrees from the y axis',
    },
    { name: 'height', type: 'float', default: 1, min: 0.001, max: 100, step: 0.01, doc: 'Tip to base, along -y' },
  ],
  lib: ['sdCone', 'polySinCos'],
  exact: true,
  lipschitz: () => 1,
  glsl: (p, a) => `sdCone(${p}, polySinCos(radians(${a.angle})), ${a.height})`,
  cpu: (p, a) => {
    const [cx, cy] = polySinCos(radians(a.angle));
    const h = a.height;
    // (qx, qy) is the base rim in the (radius, y) plane.
    const qx = h * (cx / cy);
    const qy = h * -1;
    const wx = length2(p[0], p[2]);
    const wy = p[1];
    const ta = clamp((wx * qx + wy * qy) / (qx * qx + qy * qy), 0, 1);
    const ax = wx - qx * ta;
    const ay = wy - qy * ta;
    const bx = wx - qx * clamp(wx / qx, 0, 1);
    const by = wy - qy;
    const k = sign(qy);
    const d = Math.min(ax * ax + ay * ay, bx * bx + by * by);
    const s = Math.max(k * (wx * qy - wy * qx), k * (wy - qy));
    return Math.sqrt(d) * sign(s);
  },
  bounds: (a) => {
    const [s, c] = polySinCos(radians(a.angle));
    const baseRadius = a.height * (s / c);
    return { center: [0, -a.height / 2, 0], radius: length2(a.height / 2, baseRadius) };
  },
});
