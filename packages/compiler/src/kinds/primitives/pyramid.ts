import { clamp, length2, sign } from '../../math/glslMath.js';
import { primitive } from '../types.js';

/** sdPyramid: unit square base on y = 0, apex at (0, h, 0); Quilez's sloped faces plus the base. */
function unitPyramid(x: number, y: number, z: number, h: number): number {
  const m2 = h * h + 0.25;
  let px = Math.abs(x);
  let pz = Math.abs(z);
  if (pz > px) [px, pz] = [pz, px];
  px -= 0.5;
  pz -= 0.5;
  const py = y;
  // Distance to the nearest sloped face, worked out in that face's plane.
  const qx = pz;
  const qy = h * py - 0.5 * px;
  const qz = h * px + 0.5 * py;
  const s = Math.max(-qx, 0);
  const t = clamp((qy - 0.5 * pz) / (m2 + 0.25), 0, 1);
  const a = m2 * (qx + s) * (qx + s) + qy * qy;
  const b = m2 * (qx + 0.5 * t) * (qx + 0.5 * t) + (qy - m2 * t) * (qy - m2 * t);
  const d2 = Math.min(qy, -qx * m2 - qy * 0.5) > 0 ? 0 : Math.min(a, b);
  const side = Math.sqrt((d2 + qz * qz) / m2);
  const base = Math.hypot(Math.max(px, 0), py, Math.max(pz, 0));
  return Math.min(side, base) * sign(Math.max(qz, -py));
}

export const pyramid = primitive({
  id: 'sdf.pyramid',
  title: 'Pyramid',
  category: 'primitives',
  doc: 'A square pyramid standing on the xz plane, apex up the y axis.',
  source: 'Quilez, "Distance functions" (iquilezles.org/articles/distfunctions)',
  params: [
    { name: 'height', type: 'float', default: 1, min: 0.001, max: 100, step: 0.01, doc: 'Base to apex, along +y' },
    {
      name: 'base',
      type: 'float',
      default: 1,
      min: 0.001,
      max: 100,
      step: 0.01,
      doc: 'Side length of the square base',
    },
  ],
  lib: ['sdPyramid'],
  exact: true,
  lipschitz: () => 1,
  // sdPyramid has a unit base; a uniform scale by `base` keeps the distance exact.
  glsl: (p, a) => `(sdPyramid((${p}) / (${a.base}), (${a.height}) / (${a.base})) * (${a.base}))`,
  cpu: (p, a) => unitPyramid(p[0] / a.base, p[1] / a.base, p[2] / a.base, a.height / a.base) * a.base,
  // Centred halfway up: the apex is height/2 away, the base corners sqrt(base^2/2 + height^2/4).
  bounds: (a) => ({ center: [0, a.height / 2, 0], radius: length2(a.base / Math.SQRT2, a.height / 2) }),
});
