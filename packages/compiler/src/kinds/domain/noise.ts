import type { Vec3 } from '@sdfgraph/graph';
import { mix, step } from '../../math/glslMath.js';

/*
 * CPU twins of shaders/lib/noise. The hash works on integers below 2^24 only, which float32 and float64
 * both represent and multiply exactly, so CPU and GPU hash values are identical, not merely close.
 */

/** CPU twin of noiseMod289 (x an integer, |x| < 2^24). */
export function noiseMod289(x: number): number {
  const r = x - 289 * Math.floor(x / 289);
  return r + 289 * (1 - step(-0.5, r)) - 289 * step(288.5, r);
}

/** CPU twin of noisePermute (x an integer in [0, 578)). */
export const noisePermute = (x: number): number => noiseMod289((34 * x + 10) * x);

/** CPU twin of noiseHash3: a value in [-1, 1] for a lattice point with components in [0, 289]. */
export const noiseHash3 = (i: Vec3): number =>
  noisePermute(noisePermute(noisePermute(i[0]) + i[1]) + i[2]) * (2 / 288) - 1;

/** Upper bound of |grad valueNoise3|: fade slope 3/2 times a value step of at most 2, on three axes. */
export const VALUE_NOISE_MAX_GRADIENT = 3 * Math.sqrt(3);

/** CPU twin of valueNoise3: value noise in [-1, 1]. */
export function valueNoise3(p: Vec3): number {
  const c: Vec3 = [Math.floor(p[0]), Math.floor(p[1]), Math.floor(p[2])];
  const f: Vec3 = [p[0] - c[0], p[1] - c[1], p[2] - c[2]];
  const u = f.map((t) => t * t * (3 - 2 * t)) as Vec3;
  const i: Vec3 = [noiseMod289(c[0]), noiseMod289(c[1]), noiseMod289(c[2])];
  const n = (x: number, y: number, z: number) => noiseHash3([i[0] + x, i[1] + y, i[2] + z]);
  const y0 = mix(mix(n(0, 0, 0), n(1, 0, 0), u[0]), mix(n(0, 1, 0), n(1, 1, 0), u[0]), u[1]);
  const y1 = mix(mix(n(0, 0, 1), n(1, 0, 1), u[0]), mix(n(0, 1, 1), n(1, 1, 1), u[0]), u[1]);
  return mix(y0, y1, u[2]);
}
