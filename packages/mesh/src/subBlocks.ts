import { BLOCK, BLOCK_POINTS, boxDistance, type Block, type Grid } from './grid.js';
import type { FieldSampler } from './types.js';

/** Cells along a sub-block's side: the finer level of empty-space skipping inside a block. */
const SUB = 2;
const SUBS = BLOCK / SUB;
/** Blocks sampled in one batch: two samplePoints calls each, large enough for a GPU sampler. */
export const BATCH = 64;

/** Each grid point of a block (l + 9 j + 81 k) and the sub-block holding it (the last one for the far side). */
const POINT_L = Array.from({ length: BLOCK_POINTS ** 3 }, (_, p) => p % BLOCK_POINTS);
const POINT_J = Array.from({ length: BLOCK_POINTS ** 3 }, (_, p) => Math.floor(p / BLOCK_POINTS) % BLOCK_POINTS);
const POINT_K = Array.from({ length: BLOCK_POINTS ** 3 }, (_, p) => Math.floor(p / BLOCK_POINTS ** 2));
const subOf = (c: number) => Math.min(SUBS - 1, Math.floor(c / SUB));
const SUB_OF_POINT = Int32Array.from(
  { length: BLOCK_POINTS ** 3 },
  (_, p) => subOf(POINT_L[p]) + SUBS * (subOf(POINT_J[p]) + SUBS * subOf(POINT_K[p])),
);
/** The points of each sub-block. */
const SUB_POINTS: readonly Int32Array[] = Array.from({ length: SUBS ** 3 }, (_, s) => {
  const sub = [s % SUBS, Math.floor(s / SUBS) % SUBS, Math.floor(s / (SUBS * SUBS))];
  const out: number[] = [];
  for (let k = 0; k <= SUB; k++)
    for (let j = 0; j <= SUB; j++)
      for (let l = 0; l <= SUB; l++)
        out.push(sub[0] * SUB + l + BLOCK_POINTS * (sub[1] * SUB + j + BLOCK_POINTS * (sub[2] * SUB + k)));
  return Int32Array.from(out);
});

/**
 * Samples blocks that may hold surface at a second, finer level: each block's 4^3 sub-blocks of 2
 * cells are tested by their centre distance like the blocks (one sign throughout where it exceeds the
 * half diagonal times the Lipschitz bound), and only the grid points of the sub-blocks that may hold
 * surface are sampled. A point no such sub-block holds takes the centre distance of one that holds
 * it, whose sign it shares, so the sign grid, and with it the mesh, is the one full sampling gives,
 * at a fraction of the distances where the Lipschitz bound is loose (2.6 for a twist).
 */
export async function sampleFine(
  g: Grid,
  samplePoints: NonNullable<FieldSampler['samplePoints']>,
  lipschitz: number,
  indices: number[],
): Promise<{ blocks: Block[]; sampled: number }> {
  const [nx, ny] = g.blocks;
  const coords = indices.map((i) => [i % nx, Math.floor(i / nx) % ny, Math.floor(i / (nx * ny))]);
  const perBlock = SUBS ** 3;
  const centres = new Float64Array(3 * perBlock * indices.length);
  coords.forEach(([bx, by, bz], b) => {
    for (let s = 0; s < perBlock; s++) {
      const sub = [s % SUBS, Math.floor(s / SUBS) % SUBS, Math.floor(s / (SUBS * SUBS))];
      const o = 3 * (b * perBlock + s);
      centres[o] = g.origin[0] + (bx * BLOCK + sub[0] * SUB + SUB / 2) * g.step;
      centres[o + 1] = g.origin[1] + (by * BLOCK + sub[1] * SUB + SUB / 2) * g.step;
      centres[o + 2] = g.origin[2] + (bz * BLOCK + sub[2] * SUB + SUB / 2) * g.step;
    }
  });
  const dc = new Float64Array(perBlock * indices.length);
  await samplePoints(centres, dc);
  for (let i = 0; i < dc.length; i++) dc[i] = clipped(g, dc[i], centres[3 * i], centres[3 * i + 1], centres[3 * i + 2]);
  const reach = ((SUB * g.step * Math.sqrt(3)) / 2) * Math.max(1, lipschitz) * 1.001 + g.step * 1e-3;

  // The points of every sub-block that may hold surface, once each.
  const wanted: number[] = [];
  const marks = coords.map((_, b) => {
    const mark = new Int32Array(BLOCK_POINTS ** 3).fill(-1);
    for (let s = 0; s < perBlock; s++) {
      if (Math.abs(dc[b * perBlock + s]) > reach) continue;
      for (const p of SUB_POINTS[s]) if (mark[p] < 0) mark[p] = wanted.push(b, p) / 2 - 1;
    }
    return mark;
  });
  const n = wanted.length / 2;
  const points = new Float64Array(3 * n);
  for (let w = 0; w < n; w++) {
    const [bx, by, bz] = coords[wanted[2 * w]];
    const p = wanted[2 * w + 1];
    points[3 * w] = g.origin[0] + (bx * BLOCK + POINT_L[p]) * g.step;
    points[3 * w + 1] = g.origin[1] + (by * BLOCK + POINT_J[p]) * g.step;
    points[3 * w + 2] = g.origin[2] + (bz * BLOCK + POINT_K[p]) * g.step;
  }
  const d = new Float64Array(n);
  await samplePoints(points, d);

  const blocks = coords.map(([bx, by, bz], b) => {
    const values = new Float32Array(BLOCK_POINTS ** 3);
    const sampled = new Uint8Array(values.length);
    const mark = marks[b];
    for (let p = 0; p < values.length; p++) {
      const w = mark[p];
      if (w >= 0) {
        sampled[p] = 1;
        values[p] = clipped(g, d[w], points[3 * w], points[3 * w + 1], points[3 * w + 2]);
        continue;
      }
      values[p] = dc[b * perBlock + SUB_OF_POINT[p]];
    }
    return { bx, by, bz, values, sampled };
  });
  return { blocks, sampled: dc.length + n };
}

/** The field intersected with the box; NaN (a broken field) reads as outside. */
function clipped(g: Grid, v: number, x: number, y: number, z: number): number {
  const b = boxDistance(g.box, x, y, z);
  return v !== v ? Math.abs(b) + g.step : Math.max(v, b);
}
