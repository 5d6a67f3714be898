import { trianglesCross } from './triangleOverlap.js';

/**
 * The triangles that pass through another triangle with which they share no vertex (Moller's test,
 * triangleOverlap.ts), found through a uniform grid of side `cell` over the triangles' boxes. With
 * `only`, pairs in which neither triangle is flagged are skipped (a repair round re-checks the
 * triangles around the vertices it moved). Returns a flag per triangle.
 */
export function crossingTriangles(
  positions: Float64Array | Float32Array,
  indices: Uint32Array,
  cell: number,
  only?: Uint8Array,
): Uint8Array {
  const count = indices.length / 3;
  const lo = new Float64Array(3 * count);
  const hi = new Float64Array(3 * count);
  const origin = [Infinity, Infinity, Infinity];
  for (let t = 0; t < count; t++)
    for (let a = 0; a < 3; a++) {
      const x0 = positions[3 * indices[3 * t] + a];
      const x1 = positions[3 * indices[3 * t + 1] + a];
      const x2 = positions[3 * indices[3 * t + 2] + a];
      lo[3 * t + a] = Math.min(x0, x1, x2);
      hi[3 * t + a] = Math.max(x0, x1, x2);
      origin[a] = Math.min(origin[a], lo[3 * t + a]);
    }
  const at = (x: number, a: number) => Math.floor((x - origin[a]) / cell);
  // Bucket keys as one number: 2^20 buckets an axis is far above any resolution allowed.
  const key = (i: number, j: number, k: number) => i + 1048576 * (j + 1048576 * k);
  const buckets = new Map<number, number[]>();
  for (let t = 0; t < count; t++)
    for (let k = at(lo[3 * t + 2], 2); k <= at(hi[3 * t + 2], 2); k++)
      for (let j = at(lo[3 * t + 1], 1); j <= at(hi[3 * t + 1], 1); j++)
        for (let i = at(lo[3 * t], 0); i <= at(hi[3 * t], 0); i++) {
          const b = key(i, j, k);
          const list = buckets.get(b);
          if (list) list.push(t);
          else buckets.set(b, [t]);
        }
  const eps = 1e-7 * cell;
  const out = new Uint8Array(count);
  for (const [b, list] of buckets)
    for (let m = 0; m < list.length; m++)
      for (let n = m + 1; n < list.length; n++) {
        const s = list[m];
        const t = list[n];
        if (only && !only[s] && !only[t]) continue;
        if (!boxesMeet(lo, hi, s, t)) continue;
        // Each pair once: in the bucket holding the low corner of the boxes' overlap.
        const owner = key(
          at(Math.max(lo[3 * s], lo[3 * t]), 0),
          at(Math.max(lo[3 * s + 1], lo[3 * t + 1]), 1),
          at(Math.max(lo[3 * s + 2], lo[3 * t + 2]), 2),
        );
        if (owner !== b || shareVertex(indices, s, t)) continue;
        const [a0, a1, a2] = [3 * indices[3 * s], 3 * indices[3 * s + 1], 3 * indices[3 * s + 2]];
        const [b0, b1, b2] = [3 * indices[3 * t], 3 * indices[3 * t + 1], 3 * indices[3 * t + 2]];
        if (trianglesCross(positions, a0, a1, a2, b0, b1, b2, eps)) out[s] = out[t] = 1;
      }
  return out;
}

function boxesMeet(lo: Float64Array, hi: Float64Array, s: number, t: number): boolean {
  for (let a = 0; a < 3; a++) if (lo[3 * s + a] > hi[3 * t + a] || lo[3 * t + a] > hi[3 * s + a]) return false;
  return true;
}

function shareVertex(indices: Uint32Array, s: number, t: number): boolean {
  for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) if (indices[3 * s + i] === indices[3 * t + j]) return true;
  return false;
}
