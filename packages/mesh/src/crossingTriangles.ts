import { trianglesCross } from './triangleOverlap.js';

/**
 * The triangles that pass through another triangle with which they share no vertex (Moller's test,
 * triangleOverlap.ts), found through a uniform grid of side `cell` over the triangles' boxes, kept
 * as a spatial hash in flat arrays (Teschner et al. 2003, "Optimized spatial hashing for collision
 * detection of deformable objects"): millions of triangles at resolution 256 leave no room for a
 * map of lists. With `only`, pairs in which neither triangle is flagged are skipped (a repair round
 * re-checks the triangles around the vertices it moved). Returns a flag per triangle.
 */
export function crossingTriangles(
  positions: Float64Array | Float32Array,
  indices: Uint32Array,
  cell: number,
  only?: Uint8Array,
): Uint8Array {
  const count = indices.length / 3;
  const boxes = triangleBoxes(positions, indices, cell);
  const { lo, hi } = boxes;
  // Each triangle's buckets, hashed into `slots` slots; with `only`, only the slots its triangles reach.
  const slots = Math.max(1024, 2 * count);
  const hash = (i: number, j: number, k: number) => (((i * 73856093) ^ (j * 19349663) ^ (k * 83492791)) >>> 0) % slots;
  let wanted: Uint8Array | null = null;
  if (only) {
    wanted = new Uint8Array(slots);
    for (let t = 0; t < count; t++) if (only[t]) forBuckets(lo, hi, t, (i, j, k) => (wanted![hash(i, j, k)] = 1));
  }
  const start = new Int32Array(slots + 1);
  for (let t = 0; t < count; t++)
    forBuckets(lo, hi, t, (i, j, k) => {
      const h = hash(i, j, k);
      if (!wanted || wanted[h]) start[h + 1]++;
    });
  for (let h = 0; h < slots; h++) start[h + 1] += start[h];
  const fill = start.slice(0, slots);
  const entries = new Int32Array(start[slots]);
  for (let t = 0; t < count; t++)
    forBuckets(lo, hi, t, (i, j, k) => {
      const h = hash(i, j, k);
      if (!wanted || wanted[h]) entries[fill[h]++] = t;
    });
  const eps = 1e-7 * cell;
  const out = new Uint8Array(count);
  for (let h = 0; h < slots; h++)
    for (let m = start[h]; m < start[h + 1]; m++)
      for (let n = m + 1; n < start[h + 1]; n++) {
        const s = entries[m];
        const t = entries[n];
        if (s === t || (only && !only[s] && !only[t]) || (out[s] && out[t])) continue;
        if (!boxesMeet(boxes.min, boxes.max, s, t)) continue;
        // Each pair once: in the slot of the bucket holding the low corner of the boxes' overlap.
        const owner = hash(
          Math.max(lo[3 * s], lo[3 * t]),
          Math.max(lo[3 * s + 1], lo[3 * t + 1]),
          Math.max(lo[3 * s + 2], lo[3 * t + 2]),
        );
        if (owner !== h || shareVertex(indices, s, t)) continue;
        const [a0, a1, a2] = [3 * indices[3 * s], 3 * indices[3 * s + 1], 3 * indices[3 * s + 2]];
        const [b0, b1, b2] = [3 * indices[3 * t], 3 * indices[3 * t + 1], 3 * indices[3 * t + 2]];
        if (trianglesCross(positions, a0, a1, a2, b0, b1, b2, eps)) out[s] = out[t] = 1;
      }
  return out;
}

/**
 * Each triangle's box in buckets of side `cell` (integer bucket coordinates, low and high, 3 each),
 * counted from the mesh's low corner, and the boxes themselves (float32 suffices for a coarse test).
 */
function triangleBoxes(
  p: Float64Array | Float32Array,
  indices: Uint32Array,
  cell: number,
): { lo: Int32Array; hi: Int32Array; min: Float32Array; max: Float32Array } {
  const count = indices.length / 3;
  const origin = [Infinity, Infinity, Infinity];
  for (let i = 0; i < p.length; i += 3) for (let a = 0; a < 3; a++) origin[a] = Math.min(origin[a], p[i + a]);
  const lo = new Int32Array(3 * count);
  const hi = new Int32Array(3 * count);
  const min = new Float32Array(3 * count);
  const max = new Float32Array(3 * count);
  for (let t = 0; t < count; t++)
    for (let a = 0; a < 3; a++) {
      const x0 = p[3 * indices[3 * t] + a];
      const x1 = p[3 * indices[3 * t + 1] + a];
      const x2 = p[3 * indices[3 * t + 2] + a];
      min[3 * t + a] = Math.min(x0, x1, x2) - origin[a];
      max[3 * t + a] = Math.max(x0, x1, x2) - origin[a];
      lo[3 * t + a] = Math.floor(min[3 * t + a] / cell);
      hi[3 * t + a] = Math.floor(max[3 * t + a] / cell);
    }
  return { lo, hi, min, max };
}

function forBuckets(lo: Int32Array, hi: Int32Array, t: number, f: (i: number, j: number, k: number) => void): void {
  for (let k = lo[3 * t + 2]; k <= hi[3 * t + 2]; k++)
    for (let j = lo[3 * t + 1]; j <= hi[3 * t + 1]; j++) for (let i = lo[3 * t]; i <= hi[3 * t]; i++) f(i, j, k);
}

/** Whether the two triangles' boxes overlap (a coarse test; Moller's test decides). */
function boxesMeet(lo: Float32Array, hi: Float32Array, s: number, t: number): boolean {
  for (let a = 0; a < 3; a++) if (lo[3 * s + a] > hi[3 * t + a] || lo[3 * t + a] > hi[3 * s + a]) return false;
  return true;
}

function shareVertex(indices: Uint32Array, s: number, t: number): boolean {
  for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) if (indices[3 * s + i] === indices[3 * t + j]) return true;
  return false;
}
