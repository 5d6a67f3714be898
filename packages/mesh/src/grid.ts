import { MeshError, type Box, type FieldSampler, type Point } from './types.js';

/** Cells along each side of a block: the unit of sampling and of empty-space skipping. */
export const BLOCK = 8;
/** Grid points along a block's side (the last row is shared with the next block). */
export const BLOCK_POINTS = BLOCK + 1;

/**
 * The sampling grid: cubic cells of side `step` covering the box with one more cell on each side,
 * whose outer points all lie at least a cell outside the box. The field is intersected with the box
 * (clip), so those points are outside and every surface closes where the box cuts it.
 */
export interface Grid {
  box: Box;
  /** Position of grid point (0, 0, 0). */
  origin: Point;
  step: number;
  /** Cells along each axis (grid points: one more). */
  cells: Point;
  /** Blocks along each axis. */
  blocks: Point;
}

/** Lays the grid over a box with `resolution` cells along its longest side, centred on it. */
export function makeGrid(box: Box, resolution: number): Grid {
  const size = [0, 1, 2].map((a) => box.max[a] - box.min[a]);
  const step = Math.max(...size) / resolution;
  const inner = size.map((s) => Math.max(1, Math.ceil(s / step - 1e-9)));
  const cells = inner.map((n) => n + 2) as Point;
  const origin = [0, 1, 2].map((a) => box.min[a] - step - (inner[a] * step - size[a]) / 2) as Point;
  const blocks = cells.map((n) => Math.ceil(n / BLOCK)) as Point;
  return { box, origin, step, cells, blocks };
}

/** Signed distance to the box (Quilez, "distance functions": sdBox), to clip the field with. */
export function boxDistance(box: Box, x: number, y: number, z: number): number {
  const cx = (box.min[0] + box.max[0]) / 2;
  const cy = (box.min[1] + box.max[1]) / 2;
  const cz = (box.min[2] + box.max[2]) / 2;
  const qx = Math.abs(x - cx) - (box.max[0] - box.min[0]) / 2;
  const qy = Math.abs(y - cy) - (box.max[1] - box.min[1]) / 2;
  const qz = Math.abs(z - cz) - (box.max[2] - box.min[2]) / 2;
  const ox = Math.max(qx, 0);
  const oy = Math.max(qy, 0);
  const oz = Math.max(qz, 0);
  return Math.sqrt(ox * ox + oy * oy + oz * oz) + Math.min(Math.max(qx, qy, qz), 0);
}

/** A block that may hold surface: its (BLOCK + 1)^3 clipped distances, x fastest. */
export interface Block {
  /** Block coordinates. */
  bx: number;
  by: number;
  bz: number;
  values: Float32Array;
}

/** The blocks that may hold surface, by linear block index. */
export type BlockMap = Map<number, Block>;

export const blockIndex = (g: Grid, bx: number, by: number, bz: number): number => bx + g.blocks[0] * (by + g.blocks[1] * bz);

/** Stops with MeshError('cancelled') once the signal is aborted. */
export function checkAborted(signal: AbortSignal | undefined): void {
  if (signal?.aborted) throw new MeshError('cancelled', 'Meshing was cancelled.');
}

/**
 * Samples the field on the blocks that can hold surface. A block whose centre distance exceeds its
 * half diagonal times the field's Lipschitz bound has one sign throughout (|f(p) - f(c)| <= L |p - c|),
 * so it holds no surface and is never sampled (a sparse block grid, as in libfive or NVIDIA Warp's
 * sparse marching cubes). Returns the blocks and how many points were sampled.
 */
export async function sampleBlocks(g: Grid, sampler: FieldSampler, lipschitz: number, progress: (f: number) => void, signal?: AbortSignal): Promise<{ blocks: BlockMap; sampled: number }> {
  const [nx, ny, nz] = g.blocks;
  const side = BLOCK * g.step;
  const centres = new Float32Array(nx * ny * nz);
  await sampler.sample([g.origin[0] + side / 2, g.origin[1] + side / 2, g.origin[2] + side / 2], side, g.blocks, centres);
  // The box clip is 1-Lipschitz; float32 distances want a little slack.
  const reach = (side * Math.sqrt(3)) / 2 * Math.max(1, lipschitz) * 1.001 + g.step * 1e-3;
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
  for (let n = 0; n < active.length; n++) {
    checkAborted(signal);
    const block = await sampleBlock(active[n]);
    if (hasSignChange(block.values)) blocks.set(active[n], block);
    if ((n & 15) === 0) progress(n / active.length);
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
  return { blocks, sampled };
}

/** Blocks not in `blocks` that hold one of the four cells around a crossed edge on the boundary of one of `from`. */
function missingBlocks(g: Grid, blocks: BlockMap, from: Iterable<number>): Set<number> {
  const missing = new Set<number>();
  const at = (l: number, j: number, k: number) => l + BLOCK_POINTS * (j + BLOCK_POINTS * k);
  const edge = (c: number) => c === 0 || c === BLOCK;
  for (const index of from) {
    const b = blocks.get(index)!;
    for (let k = 0; k <= BLOCK; k++)
      for (let j = 0; j <= BLOCK; j++)
        for (let l = 0; l <= BLOCK; l++) {
          const p = [l, j, k];
          for (let a = 0; a < 3; a++) {
            if (p[a] === BLOCK) continue;
            const [u, v] = [0, 1, 2].filter((x) => x !== a);
            // Edges with both other coordinates inside the block have all four cells in it.
            if (!edge(p[u]) && !edge(p[v])) continue;
            const q = [l, j, k];
            q[a]++;
            if (b.values[at(l, j, k)] < 0 === b.values[at(q[0], q[1], q[2])] < 0) continue;
            const global = [b.bx * BLOCK + l, b.by * BLOCK + j, b.bz * BLOCK + k];
            for (const [du, dv] of [[-1, -1], [0, -1], [0, 0], [-1, 0]]) {
              const c = [global[0], global[1], global[2]];
              c[u] += du;
              c[v] += dv;
              const bc = c.map((x) => Math.floor(x / BLOCK));
              if (bc.some((x, axis) => x < 0 || x >= g.blocks[axis])) continue;
              const i = blockIndex(g, bc[0], bc[1], bc[2]);
              if (!blocks.has(i)) missing.add(i);
            }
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
