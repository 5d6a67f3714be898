import {
  BLOCK,
  BLOCK_POINTS,
  blockIndex,
  boxDistance,
  checkAborted,
  type Block,
  type BlockMap,
  type Grid,
} from './grid.js';
import { BATCH, sampleFine } from './subBlocks.js';
import type { FieldSampler, Point } from './types.js';

/**
 * Samples the field on the blocks that can hold surface. A block whose centre distance exceeds its
 * half diagonal times the field's Lipschitz bound has one sign throughout (|f(p) - f(c)| <= L |p - c|),
 * so it holds no surface and is never sampled (a sparse block grid, as in libfive or NVIDIA Warp's
 * sparse marching cubes). With samplePoints, blocks are sampled in batches at a finer level
 * (subBlocks.ts). Returns the blocks and how many points were sampled.
 */
export async function sampleBlocks(
  g: Grid,
  sampler: FieldSampler,
  lipschitz: number,
  progress: (f: number) => void,
  signal?: AbortSignal,
): Promise<{ blocks: BlockMap; sampled: number }> {
  const [nx, ny, nz] = g.blocks;
  const side = BLOCK * g.step;
  const centres = new Float32Array(nx * ny * nz);
  await sampler.sample(
    [g.origin[0] + side / 2, g.origin[1] + side / 2, g.origin[2] + side / 2],
    side,
    g.blocks,
    centres,
  );
  // The box clip is 1-Lipschitz; float32 distances want a little slack.
  const reach = ((side * Math.sqrt(3)) / 2) * Math.max(1, lipschitz) * 1.001 + g.step * 1e-3;
  const blocks: BlockMap = new Map();
  const active: number[] = [];
  for (let bz = 0; bz < nz; bz++)
    for (let by = 0; by < ny; by++)
      for (let bx = 0; bx < nx; bx++) {
        const i = blockIndex(g, bx, by, bz);
        const c = [g.origin[0] + (bx + 0.5) * side, g.origin[1] + (by + 0.5) * side, g.origin[2] + (bz + 0.5) * side];
        const d = Math.max(centres[i], boxDistance(g.box, c[0], c[1], c[2]));
        if (!(Math.abs(d) > reach)) active.push(i);
      }
  let sampled = centres.length;
  const sampleBlock = async (i: number): Promise<Block> => {
    const bx = i % nx;
    const by = Math.floor(i / nx) % ny;
    const bz = Math.floor(i / (nx * ny));
    const o: Point = [g.origin[0] + bx * side, g.origin[1] + by * side, g.origin[2] + bz * side];
    const values = new Float32Array(BLOCK_POINTS ** 3);
    await sampler.sample(o, g.step, [BLOCK_POINTS, BLOCK_POINTS, BLOCK_POINTS], values);
    clip(g, o, values);
    sampled += values.length;
    return { bx, by, bz, values };
  };
  const samplePoints = sampler.samplePoints?.bind(sampler);
  for (let n = 0; n < active.length; n += samplePoints ? BATCH : 1) {
    checkAborted(signal);
    const batch = samplePoints
      ? await sampleFine(g, samplePoints, lipschitz, active.slice(n, n + BATCH))
      : { blocks: [await sampleBlock(active[n])], sampled: 0 };
    sampled += batch.sampled;
    for (const block of batch.blocks)
      if (hasSignChange(block.values)) blocks.set(blockIndex(g, block.bx, block.by, block.bz), block);
    progress(n / active.length);
  }
  // The Lipschitz factors of fractal estimates are empirical: where one is exceeded a block beside
  // a crossing was skipped. Every block that holds a cell around a crossing is sampled, until none is missing.
  let missing = missingBlocks(g, blocks, blocks.keys());
  while (missing.size > 0) {
    checkAborted(signal);
    const added: number[] = [];
    for (const i of missing) {
      blocks.set(i, await sampleBlock(i));
      added.push(i);
    }
    missing = missingBlocks(g, blocks, added);
  }
  agreeOnShared(g, blocks);
  return { blocks, sampled };
}

/**
 * Blocks share their boundary points. Where one block sampled a point and its neighbour took a
 * sub-block's centre distance for it, the two agree in sign only while the Lipschitz bound holds, and
 * neighbouring cells must see one sign grid. So every shared point takes the sampled value where some
 * block has one, else the first block's (in block order).
 */
function agreeOnShared(g: Grid, blocks: BlockMap): void {
  const at = (l: number, j: number, k: number) => l + BLOCK_POINTS * (j + BLOCK_POINTS * k);
  const holders: { block: Block; p: number }[] = [];
  for (const b of blocks.values()) {
    if (!b.sampled) continue;
    for (const p of BOUNDARY_POINTS) {
      if (b.sampled[p]) continue;
      const l = p % BLOCK_POINTS;
      const j = Math.floor(p / BLOCK_POINTS) % BLOCK_POINTS;
      const k = Math.floor(p / (BLOCK_POINTS * BLOCK_POINTS));
      // The blocks holding this point: one step down on each axis where it lies on the low side, up on the high side.
      holders.length = 0;
      for (let dz = -1; dz <= 1; dz++)
        for (let dy = -1; dy <= 1; dy++)
          for (let dx = -1; dx <= 1; dx++) {
            const ql = l - dx * BLOCK;
            const qj = j - dy * BLOCK;
            const qk = k - dz * BLOCK;
            if (ql < 0 || qj < 0 || qk < 0 || ql > BLOCK || qj > BLOCK || qk > BLOCK) continue;
            const [x, y, z] = [b.bx + dx, b.by + dy, b.bz + dz];
            if (x < 0 || y < 0 || z < 0 || x >= g.blocks[0] || y >= g.blocks[1] || z >= g.blocks[2]) continue;
            const other = blocks.get(blockIndex(g, x, y, z));
            if (other) holders.push({ block: other, p: at(ql, qj, qk) });
          }
      const real = holders.find((h) => !h.block.sampled || h.block.sampled[h.p]);
      const first = holders.reduce(
        (a, h) =>
          blockIndex(g, h.block.bx, h.block.by, h.block.bz) < blockIndex(g, a.block.bx, a.block.by, a.block.bz) ? h : a,
        holders[0],
      );
      b.values[p] = (real ?? first).block.values[(real ?? first).p];
    }
  }
}

/** The points on a block's boundary. */
const BOUNDARY_POINTS: readonly number[] = Array.from({ length: BLOCK_POINTS ** 3 }, (_, p) => p).filter((p) => {
  const c = [
    p % BLOCK_POINTS,
    Math.floor(p / BLOCK_POINTS) % BLOCK_POINTS,
    Math.floor(p / (BLOCK_POINTS * BLOCK_POINTS)),
  ];
  return c.some((x) => x === 0 || x === BLOCK);
});

/** The grid edges on a block's boundary surface (the others have all four cells in the block): point, axis. */
const BOUNDARY_EDGES: readonly (readonly [number, number, number, number])[] = (() => {
  const out: [number, number, number, number][] = [];
  const onSide = (c: number) => c === 0 || c === BLOCK;
  for (let k = 0; k <= BLOCK; k++)
    for (let j = 0; j <= BLOCK; j++)
      for (let l = 0; l <= BLOCK; l++) {
        const p = [l, j, k];
        for (let a = 0; a < 3; a++) {
          const [u, v] = [0, 1, 2].filter((x) => x !== a);
          if (p[a] < BLOCK && (onSide(p[u]) || onSide(p[v]))) out.push([l, j, k, a]);
        }
      }
  return out;
})();

/** Blocks not in `blocks` that hold one of the four cells around a crossed edge on the boundary of one of `from`. */
function missingBlocks(g: Grid, blocks: BlockMap, from: Iterable<number>): Set<number> {
  const missing = new Set<number>();
  const at = (l: number, j: number, k: number) => l + BLOCK_POINTS * (j + BLOCK_POINTS * k);
  const c = [0, 0, 0];
  for (const index of from) {
    const b = blocks.get(index)!;
    for (const [l, j, k, a] of BOUNDARY_EDGES) {
      const d0 = b.values[at(l, j, k)];
      const d1 = b.values[at(l + (a === 0 ? 1 : 0), j + (a === 1 ? 1 : 0), k + (a === 2 ? 1 : 0))];
      if (d0 < 0 === d1 < 0) continue;
      const u = a === 0 ? 1 : 0;
      const v = a === 2 ? 1 : 2;
      for (let q = 0; q < 4; q++) {
        c[0] = b.bx * BLOCK + l;
        c[1] = b.by * BLOCK + j;
        c[2] = b.bz * BLOCK + k;
        c[u] -= q & 1;
        c[v] -= q >> 1;
        const bx = Math.floor(c[0] / BLOCK);
        const by = Math.floor(c[1] / BLOCK);
        const bz = Math.floor(c[2] / BLOCK);
        if (bx < 0 || by < 0 || bz < 0 || bx >= g.blocks[0] || by >= g.blocks[1] || bz >= g.blocks[2]) continue;
        const i = blockIndex(g, bx, by, bz);
        if (!blocks.has(i)) missing.add(i);
      }
    }
  }
  return missing;
}

/** Intersects the sampled field with the box, and makes points beyond the grid's last cell outside. */
function clip(g: Grid, o: Point, values: Float32Array): void {
  let i = 0;
  for (let k = 0; k < BLOCK_POINTS; k++)
    for (let j = 0; j < BLOCK_POINTS; j++)
      for (let l = 0; l < BLOCK_POINTS; l++, i++) {
        const v = values[i];
        const d = boxDistance(g.box, o[0] + l * g.step, o[1] + j * g.step, o[2] + k * g.step);
        // NaN (a broken field) reads as outside, so it never opens a hole in the surface.
        values[i] = v > d ? v : d !== d || v !== v ? Math.abs(d) + g.step : d;
      }
}

function hasSignChange(values: Float32Array): boolean {
  const first = values[0] < 0;
  for (let i = 1; i < values.length; i++) if (values[i] < 0 !== first) return true;
  return false;
}
