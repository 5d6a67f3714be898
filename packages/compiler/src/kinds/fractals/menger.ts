import { length, maxComp, mod, vabs, vmax } from '../../math/glslMath.js';
import { primitive } from '../types.js';

/** Quilez's Menger DE: each level carves the cross of square holes at three times the frequency. */
export const menger = primitive({
  id: 'fractal.menger',
  title: 'Menger Sponge',
  category: 'fractals',
  doc: "The Menger sponge in a cube of half size `size` (the paper's first scene); iterations 0 is the plain cube. A bound, Lipschitz 1.",
  source: 'Quilez, "Menger fractal" (iquilezles.org/articles/menger)',
  params: [
    { name: 'iterations', type: 'int', default: 4, min: 0, max: 8, step: 1, doc: 'Levels of holes (hard cap 8)' },
    { name: 'size', type: 'float', default: 1, min: 0.001, max: 100, step: 0.01, doc: 'Half size of the cube' },
  ],
  lib: ['sdMenger'],
  exact: false,
  // each carving term (min of Chebyshev-like maxima) - 1)/s has gradient norm 1; the max of 1-Lipschitz terms is 1-Lipschitz
  lipschitz: () => 1,
  glsl: (p, a) => `sdMenger(${p}, ${a.iterations}, ${a.size})`,
  cpu: (p, a) => {
    const q: [number, number, number] = [p[0] / a.size, p[1] / a.size, p[2] / a.size];
    const b = vabs(q).map((v) => v - 1) as [number, number, number];
    let d = length(vmax(b, 0)) + Math.min(maxComp(b), 0);
    let s = 1;
    for (let i = 0; i < 8; i++) {
      if (i >= a.iterations) break;
      const r = q.map((v) => Math.abs(1 - 3 * Math.abs(mod(v * s, 2) - 1)));
      s *= 3;
      const da = Math.max(r[0], r[1]);
      const db = Math.max(r[1], r[2]);
      const dc = Math.max(r[2], r[0]);
      d = Math.max(d, (Math.min(da, Math.min(db, dc)) - 1) / s);
    }
    return d * a.size;
  },
  bounds: (a) => ({ center: [0, 0, 0], radius: a.size * Math.sqrt(3) }),
});
