/**
 * The colour maps of the steps and quality view modes, written as in shaders/raymarch/common.glsl
 * (sg_heat, sg_qualityRamp) so that the legend shows the colours the shader draws.
 */

type Rgb = [number, number, number];

const clamp01 = (v: number) => Math.min(1, Math.max(0, v));
const smoothstep = (a: number, b: number, x: number) => {
  const t = clamp01((x - a) / (b - a));
  return t * t * (3 - 2 * t);
};
const mix = (a: Rgb, b: Rgb, t: number): Rgb => [
  a[0] + (b[0] - a[0]) * t,
  a[1] + (b[1] - a[1]) * t,
  a[2] + (b[2] - a[2]) * t,
];

/** sg_heat: blue -> cyan -> green -> yellow -> red over 0..1; above 1, white. */
export function heat(x: number): Rgb {
  if (x > 1) return [1, 1, 1];
  const v = clamp01(x);
  const c: Rgb = [clamp01(4 * v - 2), clamp01(2 - Math.abs(4 * v - 2)), clamp01(2 - 4 * v)];
  return mix([0.05, 0.05, 0.3], c, smoothstep(0, 0.1, v));
}

/** sg_qualityRamp of e = | |grad f| - 1 |: green (exact) -> yellow (0.25) -> red (1 and more). */
export function qualityRamp(e: number): Rgb {
  const v = clamp01(e);
  const a = mix([0.1, 0.75, 0.2], [1, 0.9, 0.1], smoothstep(0, 0.25, v));
  return mix(a, [0.9, 0.1, 0.1], smoothstep(0.25, 1, v));
}

/** "rgb(r g b)" for CSS. */
export const cssRgb = (c: Rgb) => `rgb(${c.map((v) => Math.round(v * 255)).join(' ')})`;

/** A CSS linear-gradient sampling `map` at `stops` points of its 0..`top` domain. */
export function gradientOf(map: (x: number) => Rgb, top = 1, stops = 9): string {
  const parts = Array.from(
    { length: stops },
    (_, i) => `${cssRgb(map((i / (stops - 1)) * top))} ${((i / (stops - 1)) * 100).toFixed(1)}%`,
  );
  return `linear-gradient(to right, ${parts.join(', ')})`;
}
