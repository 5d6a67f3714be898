/** Image and timing statistics for the benchmark (pure functions over RGBA bytes, top row first). */

export interface Rgba {
  width: number;
  height: number;
  data: Uint8Array;
}

/** The value below which `q` (0..1) of the sorted values lie (nearest rank). */
export function quantile(sorted: ArrayLike<number>, q: number): number {
  if (sorted.length === 0) return NaN;
  const i = Math.min(sorted.length - 1, Math.max(0, Math.ceil(q * sorted.length) - 1));
  return sorted[i];
}

export function median(values: readonly number[]): number {
  return quantile(Float64Array.from(values).sort(), 0.5);
}

/** Per-pixel counts of a countEvals render: R + 256 G + 65536 B. */
export function evalCounts(img: Rgba): Uint32Array {
  const out = new Uint32Array(img.width * img.height);
  for (let i = 0, o = 0; i < out.length; i++, o += 4)
    out[i] = img.data[o] + 256 * img.data[o + 1] + 65536 * img.data[o + 2];
  return out;
}

export interface CountStats {
  mean: number;
  p95: number;
  max: number;
}

/** Mean, 95th percentile and maximum of a countEvals render. */
export function countStats(img: Rgba): CountStats {
  const c = evalCounts(img);
  let sum = 0;
  for (const v of c) sum += v;
  const sorted = c.slice().sort();
  return { mean: sum / c.length, p95: quantile(sorted, 0.95), max: sorted[sorted.length - 1] ?? 0 };
}

/** Mean absolute difference over the R, G and B bytes of two same-sized images (0..255). */
export function meanAbsError(a: Rgba, b: Rgba): number {
  if (a.width !== b.width || a.height !== b.height) throw new Error('meanAbsError: sizes differ');
  let sum = 0;
  for (let o = 0; o < a.data.length; o += 4)
    sum +=
      Math.abs(a.data[o] - b.data[o]) +
      Math.abs(a.data[o + 1] - b.data[o + 1]) +
      Math.abs(a.data[o + 2] - b.data[o + 2]);
  return sum / ((a.data.length / 4) * 3);
}

/**
 * Which pixels' primary rays hit, from a depth-mode render whose depth range exceeds the march's
 * far limit: misses are exactly white (paper 3.3.2 depth mode), hits darker.
 */
export function hitMask(depth: Rgba): Uint8Array {
  const out = new Uint8Array(depth.width * depth.height);
  for (let i = 0, o = 0; i < out.length; i++, o += 4) out[i] = depth.data[o] < 255 ? 1 : 0;
  return out;
}

/** Pixels that hit in one mask and miss in the other. */
export function holes(a: Uint8Array, b: Uint8Array): number {
  let n = 0;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) n++;
  return n;
}
