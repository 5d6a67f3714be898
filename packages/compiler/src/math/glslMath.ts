import type { Vec3 } from '@sdfgraph/graph';

/**
 * GLSL built-ins in TypeScript, with GLSL's exact definitions (GLSL ES 3.00 spec, section 8),
 * so that CPU evaluation follows the same maths as the shader.
 */
export const clamp = (x: number, lo: number, hi: number): number => Math.min(Math.max(x, lo), hi);
export const mix = (a: number, b: number, t: number): number => a * (1 - t) + b * t;
export const step = (edge: number, x: number): number => (x < edge ? 0 : 1);
/** GLSL mod: x - y * floor(x / y) (sign follows y, unlike JavaScript's %). */
export const mod = (x: number, y: number): number => x - y * Math.floor(x / y);
export const sign = (x: number): number => (x > 0 ? 1 : x < 0 ? -1 : 0);

export const add = (a: Vec3, b: Vec3): Vec3 => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
export const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
export const mul = (a: Vec3, b: Vec3): Vec3 => [a[0] * b[0], a[1] * b[1], a[2] * b[2]];
export const scale = (a: Vec3, s: number): Vec3 => [a[0] * s, a[1] * s, a[2] * s];
export const dot = (a: Vec3, b: Vec3): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
export const cross = (a: Vec3, b: Vec3): Vec3 => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];
export const length = (a: Vec3): number => Math.hypot(a[0], a[1], a[2]);
export const length2 = (x: number, y: number): number => Math.hypot(x, y);
export const normalize = (a: Vec3): Vec3 => scale(a, 1 / length(a));
export const vabs = (a: Vec3): Vec3 => [Math.abs(a[0]), Math.abs(a[1]), Math.abs(a[2])];
export const vmax = (a: Vec3, s: number): Vec3 => [Math.max(a[0], s), Math.max(a[1], s), Math.max(a[2], s)];
export const vclamp = (a: Vec3, lo: Vec3, hi: Vec3): Vec3 => [
  clamp(a[0], lo[0], hi[0]),
  clamp(a[1], lo[1], hi[1]),
  clamp(a[2], lo[2], hi[2]),
];
export const maxComp = (a: Vec3): number => Math.max(a[0], a[1], a[2]);
export const minComp = (a: Vec3): number => Math.min(a[0], a[1], a[2]);
export const radians = (deg: number): number => (deg * Math.PI) / 180;
export const vfloor = (a: Vec3): Vec3 => [Math.floor(a[0]), Math.floor(a[1]), Math.floor(a[2])];
/** Component-wise GLSL mix(a, b, t) with a vec3 t. */
export const vmix = (a: Vec3, b: Vec3, t: Vec3): Vec3 => [
  mix(a[0], b[0], t[0]),
  mix(a[1], b[1], t[1]),
  mix(a[2], b[2], t[2]),
];

/** Signed distance to a box of half extents `half` about the origin (Quilez, "Distance functions"). */
export function boxDistance(p: Vec3, half: Vec3): number {
  const q = sub(vabs(p), half);
  return length(vmax(q, 0)) + Math.min(maxComp(q), 0);
}
