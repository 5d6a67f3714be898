import type { Vec3 } from '@sdfgraph/graph';
import { length, length2 } from '../../math/glslMath.js';
import { primitive } from '../types.js';
import { polySinCos } from '../../math/trig.js';

/**
 * Lipschitz factor of the Mandelbulb DE, empirical: marching rays with 1.0 overstepped the zero set on ~0.5% of rays
 * (powers 8-16), with 1.25 on none of 1,800 (powers 2-16, iterations 3-16, bailout 1.5-12); marching.test.ts checks it.
 */
const MANDELBULB_L = 1.25;

export const mandelbulb = primitive({
  id: 'fractal.mandelbulb',
  title: 'Mandelbulb',
  category: 'fractals',
  doc:
    'The Mandelbulb z -> z^power + p in spherical coordinates, DE 0.5 log(r) r / dr; negative inside. An estimate; ' +
    'the Lipschitz factor 1.25 is an empirical bound.',
  source: 'Quilez, "Mandelbulb" (iquilezles.org/articles/mandelbulb), after White and Nylander (2009)',
  params: [
    { name: 'power', type: 'float', default: 8, min: 2, max: 16, step: 0.1 },
    { name: 'iterations', type: 'int', default: 8, min: 0, max: 16, step: 1, doc: 'Hard cap 16' },
    {
      name: 'bailout',
      type: 'float',
      default: 4,
      min: 1.5,
      max: 12,
      step: 0.1,
      doc: 'Escape radius; larger keeps the DE continuous where the orbit escapes (12 keeps power 16 inside float32)',
    },
  ],
  lib: ['sdMandelbulb'],
  exact: false,
  lipschitz: () => MANDELBULB_L,
  glsl: (p, a) => `sdMandelbulb(${p}, ${a.power}, ${a.iterations}, ${a.bailout})`,
  cpu: (p, a) => {
    let w: Vec3 = p;
    let dr = 1;
    let r = length(w);
    for (let i = 0; i < 16; i++) {
      if (i >= a.iterations || r > a.bailout) break;
      const rxz = length2(w[0], w[2]);
      const theta = rxz === 0 && w[1] === 0 ? 0 : Math.atan2(rxz, w[1]);
      const phi = w[0] === 0 && w[2] === 0 ? 0 : Math.atan2(w[0], w[2]);
      const rp = Math.pow(r, a.power - 1);
      dr = a.power * rp * dr + 1;
      const st = polySinCos(a.power * theta);
      const sf = polySinCos(a.power * phi);
      const rn = rp * r;
      w = [p[0] + rn * (st[0] * sf[0]), p[1] + rn * st[1], p[2] + rn * (st[0] * sf[1])];
      r = length(w);
    }
    r = Math.max(r, 1e-20);
    // far away 0.5 r log r outgrows the distance; the origin is in the set, so |p| caps it safely
    return Math.min((0.5 * Math.log(r) * r) / dr, length(p));
  },
  // |p| > 2^(1/(power-1)) makes |z| grow every step (|z^n + p| >= |z|^n - |p|), so the DE stays positive there;
  // iterations 0 gives the unit sphere
  bounds: (a) => ({ center: [0, 0, 0], radius: 1.01 * Math.max(1, Math.pow(2, 1 / (Math.max(a.power, 2) - 1))) }),
});
