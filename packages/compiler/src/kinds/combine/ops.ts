import { clamp, length2, mix } from '../../math/glslMath.js';

/*
 * CPU twins of the shaders/lib/combine functions, operation for operation, so the CPU evaluator and the
 * shader agree to float32 rounding. Names and argument order match the GLSL.
 */

/** Quilez's quadratic polynomial smin; also the weight `h` of d1 that the blends reuse. */
export const smoothUnionH = (d1: number, d2: number, k: number): number =>
  clamp(0.5 + (0.5 * (d2 - d1)) / Math.max(k, 1e-6), 0, 1);
export function opSmoothUnion(d1: number, d2: number, k: number): number {
  const h = smoothUnionH(d1, d2, k);
  return mix(d2, d1, h) - k * h * (1 - h);
}
export const opSmoothIntersection = (d1: number, d2: number, k: number): number => -opSmoothUnion(-d1, -d2, k);
/** d1 minus d2 (Quilez's own opSmoothSubtraction cuts d1 out of d2). */
export const opSmoothSubtraction = (d1: number, d2: number, k: number): number => opSmoothIntersection(d1, -d2, k);

export const fOpUnionChamfer = (a: number, b: number, r: number): number =>
  Math.min(Math.min(a, b), (a - r + b) * Math.sqrt(0.5));
export const fOpIntersectionChamfer = (a: number, b: number, r: number): number =>
  Math.max(Math.max(a, b), (a + r + b) * Math.sqrt(0.5));
export const fOpDifferenceChamfer = (a: number, b: number, r: number): number => fOpIntersectionChamfer(a, -b, r);

export const fOpUnionRound = (a: number, b: number, r: number): number =>
  Math.max(r, Math.min(a, b)) - length2(Math.max(r - a, 0), Math.max(r - b, 0));
export const fOpIntersectionRound = (a: number, b: number, r: number): number =>
  Math.min(-r, Math.max(a, b)) + length2(Math.max(r + a, 0), Math.max(r + b, 0));
export const fOpDifferenceRound = (a: number, b: number, r: number): number => fOpIntersectionRound(a, -b, r);

/**
 * Material weight ramp: 0 where `x <= -k`, 1 where `x >= k`, linear between. `x` is how far b's term leads
 * a's in the operation (union: da - db; intersection: db - da; subtraction: -db - da), so the weight
 * follows whichever term the result follows and blends across the k-wide seam.
 */
export const blendRamp = (x: number, k: number): number => clamp(0.5 + (0.5 * x) / Math.max(k, 1e-6), 0, 1);
/** GLSL twin of `blendRamp`. */
export const blendRampGlsl = (x: string, k: string): string => `clamp(0.5 + 0.5 * (${x}) / max(${k}, 1e-6), 0.0, 1.0)`;
