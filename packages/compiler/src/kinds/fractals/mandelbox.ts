import type { Vec3 } from '@sdfgraph/graph';
import { dot, length, maxComp, vabs, vmax } from '../../math/glslMath.js';
import { primitive } from '../types.js';

/**
 * Half size of the cube that holds the Mandelbox: 2(s+1)/(s-1) for s > 1 and 2 for s < -1 (Lowe; every point just
 * outside escapes, checked numerically for several radii). The DE is clipped to it, which also bounds |s| <= 1.
 */
export const mandelboxHalfSize = (scale: number): number =>
  scale < -1 ? 2 : (2 * (Math.abs(scale) + 1)) / Math.max(Math.abs(scale) - 1, 0.04);

/**
 * Lipschitz factor of the Mandelbox DE, empirical: marching rays with 1.0 overstepped at 4 iterations (3 of 200 rays),
 * with 1.25 on none of 1,600 (scales -2.5 to 3, iterations 4-20, several radii); marching.test.ts checks it.
 */
const MANDELBOX_L = 1.25;

export const mandelbox = primitive({
  id: 'fractal.mandelbox',
  title: 'Mandelbox',
  category: 'fractals',
  doc:
    "Lowe's Mandelbox (box fold, sphere fold, scale), clipped to its cube; |scale| <= 1 is no fractal (orbits " +
    'mostly stay bounded, so the clip cube shows). An estimate; the Lipschitz factor 1.25 is an empirical bound.',
  source: 'Lowe, "Mandelbox" (fractalforums.com, 2010); DE offset after Rrrola (fractalforums.com, 2010)',
  params: [
    {
      name: 'scale',
      type: 'float',
      default: 2,
      min: -3,
      max: 3,
      step: 0.01,
      doc: 'Use |scale| > 1 (2 and -1.5 are the classic ones)',
    },
    {
      name: 'minRadius',
      type: 'float',
      default: 0.5,
      min: 0.05,
      max: 2,
      step: 0.01,
      doc: 'Inside it the sphere fold scales by a constant',
    },
    {
      name: 'fixedRadius',
      type: 'float',
      default: 1,
      min: 0.1,
      max: 2,
      step: 0.01,
      doc: 'Outside it the sphere fold does nothing',
    },
    {
      name: 'iterations',
      type: 'int',
      default: 12,
      min: 0,
      max: 20,
      step: 1,
      doc: 'Hard cap 20; negative scales want 15-20',
    },
  ],
  lib: ['sdMandelbox'],
  exact: false,
  lipschitz: () => MANDELBOX_L,
  glsl: (p, a) => `sdMandelbox(${p}, ${a.scale}, ${a.minRadius}, ${a.fixedRadius}, ${a.iterations})`,
  cpu: (p, a) => {
    const m2 = a.minRadius * a.minRadius;
    const f2 = a.fixedRadius * a.fixedRadius;
    let z: Vec3 = p;
    let dr = 1;
    for (let i = 0; i < 20; i++) {
      if (i >= a.iterations) break;
      z = z.map((v) => Math.min(Math.max(v, -1), 1) * 2 - v) as Vec3;
      const k = Math.max(f2 / Math.max(dot(z, z), m2), 1);
      const sk = a.scale * k;
      z = [z[0] * sk + p[0], z[1] * sk + p[1], z[2] * sk + p[2]];
      dr = dr * (Math.abs(a.scale) * k) + 1;
    }
    const h = mandelboxHalfSize(a.scale);
    const q = vabs(p).map((v) => v - h) as Vec3;
    const box = length(vmax(q, 0)) + Math.min(maxComp(q), 0);
    return Math.max((length(z) - Math.abs(a.scale - 1)) / dr, box);
  },
  bounds: (a) => ({ center: [0, 0, 0], radius: Math.sqrt(3) * mandelboxHalfSize(a.scale) }),
});
