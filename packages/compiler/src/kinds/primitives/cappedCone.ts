import { clamp, length2 } from '../../math/glslMath.js';
import { primitive } from '../types.js';

export const cappedCone = primitive({
  id: 'sdf.cappedCone',
  title: 'Capped Cone',
  category: 'primitives',
  doc: 'A cone cut flat at both ends (a frustum) along the y axis.',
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
    {
      name: 'bottomRadius',
      type: 'float',
      default: 0.5,
      min: 0,
      max: 100,
      step: 0.01,
      doc: 'Radius at y = -halfHeight',
    },
    { name: 'topRadius', type: 'float', default: 0.2, min: 0, max: 100, step: 0.01, doc: 'Radius at y = +halfHeight' },
  ],
  lib: ['sdCappedCone'],
  exact: true,
  lipschitz: () => 1,
  glsl: (p, a) => `sdCappedCone(${p}, ${a.halfHeight}, ${a.bottomRadius}, ${a.topRadius})`,
  cpu: (p, a) => {
    const h = a.halfHeight;
    const r1 = a.bottomRadius;
    const r2 = a.topRadius;
    const qx = length2(p[0], p[2]);
    const qy = p[1];
    const k2x = r2 - r1;
    const k2y = 2 * h;
    const cax = qx - Math.min(qx, qy < 0 ? r1 : r2);
    const cay = Math.abs(qy) - h;
    const t = clamp(((r2 - qx) * k2x + (h - qy) * k2y) / (k2x * k2x + k2y * k2y), 0, 1);
    const cbx = qx - r2 + k2x * t;
    const cby = qy - h + k2y * t;
    const s = cbx < 0 && cay < 0 ? -1 : 1;
    return s * Math.sqrt(Math.min(cax * cax + cay * cay, cbx * cbx + cby * cby));
  },
  bounds: (a) => ({ center: [0, 0, 0], radius: length2(a.halfHeight, Math.max(a.bottomRadius, a.topRadius)) }),
});
