import type { Vec3 } from '@sdfgraph/graph';
import { clamp, length } from '../../math/glslMath.js';
import { primitive } from '../types.js';

/**
 * Radius R (R^2 - R = |c|) outside which |z^2 + c| >= |z|^2 - |c| > |z|: the orbit grows, so the filled Julia set K
 * (which z^2 + c maps onto itself) and the zero set of the DE (|z_N| <= R after the last iteration) lie inside it;
 * R >= 1.
 */
export function juliaRadius(c: Vec3, cw: number): number {
  return 0.5 + Math.sqrt(0.25 + length4(c[0], c[1], c[2], cw));
}

/** |v| of a 4-vector as GLSL's length(vec4) (sqrt of the dot product). */
const length4 = (x: number, y: number, z: number, w: number): number => Math.sqrt(x * x + y * y + z * z + w * w);

/**
 * Lipschitz factor of the Julia DE, empirical: marching rays with 1.0 overstepped on 1 of 2,940 (by 4 %; seven
 * constants, connected and dust, iterations 0-16), with 1.1 on none. marching.test.ts checks it.
 */
const JULIA_L = 1.1;

/** Squared bailout radius (|z| > 16, as Quilez): far enough for the estimate, near enough to escape within the cap. */
const BAILOUT2 = 256;

export const julia = primitive({
  id: 'fractal.julia',
  title: 'Quaternion Julia',
  category: 'fractals',
  doc:
    'The quaternion Julia set of z^2 + (c, cw) on the slice w = 0, as the surface |z| = R after N iterations (R ' +
    'its escape radius): a sphere at 0 iterations, tightening onto the set as N grows. Connected when c.x + |(c.y, ' +
    'c.z, cw)| i is in the Mandelbrot set. DE 0.5 |z| log(|z| / R^(2^(n-N))) / |dz|; negative inside. An estimate; ' +
    'the Lipschitz factor 1.1 is an empirical bound.',
  source:
    'Quilez, "3D Julia sets" (iquilezles.org/articles/juliasets3d); Crane, "Ray Tracing Quaternion Julia Sets on the GPU" (2004)',
  params: [
    // -0.12 + |(-0.6, -0.45, -0.1)| i = -0.12 + 0.76i is deep in the Mandelbrot set's period-3 bulb (cycle multiplier
    // 0.13): a connected set, and a surface that settles within a few iterations
    {
      name: 'c',
      type: 'vec3',
      default: [-0.12, -0.6, -0.45],
      min: -2,
      max: 2,
      step: 0.001,
      doc: 'Real, i and j parts of the constant',
    },
    { name: 'cw', type: 'float', default: -0.1, min: -2, max: 2, step: 0.001, doc: 'k part of the constant' },
    { name: 'iterations', type: 'int', default: 10, min: 0, max: 16, step: 1, doc: 'Hard cap 16' },
  ],
  lib: ['sdQuaternionJulia'],
  exact: false,
  lipschitz: () => JULIA_L,
  glsl: (p, a) => `sdQuaternionJulia(${p}, ${a.c}, ${a.cw}, ${a.iterations})`,
  cpu: (p, a) => {
    const R = juliaRadius(a.c, a.cw);
    let [x, y, z, w] = [p[0], p[1], p[2], 0];
    let md2 = 1;
    let mz2 = x * x + y * y + z * z + w * w;
    let n = 0;
    for (let i = 0; i < 16; i++) {
      if (i >= a.iterations || mz2 > BAILOUT2) break;
      md2 = Math.max(md2 * 4 * mz2, 1e-20);
      const x2 = 2 * x;
      [x, y, z, w] = [x * x - (y * y + z * z + w * w) + a.c[0], x2 * y + a.c[1], x2 * z + a.c[2], x2 * w + a.cw];
      mz2 = x * x + y * y + z * z + w * w;
      n++;
    }
    mz2 = Math.max(mz2, 1e-20);
    // the level |z_N| = R after n of N iterations is |z_n| = R^(2^(n-N)) (see the GLSL)
    const d =
      0.25 * Math.sqrt(mz2 / md2) * (Math.log(mz2) - Math.pow(2, n - Math.min(a.iterations, 16)) * 2 * Math.log(R));
    // near preimages of the critical point |dz| -> 0 blows the estimate up, which -R (inside) and |p| + R cap
    return clamp(d, -R, length(p) + R);
  },
  bounds: (a) => ({ center: [0, 0, 0], radius: 1.01 * juliaRadius(a.c, a.cw) }),
});
