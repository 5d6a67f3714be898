import { MeshError, type Box, type Point } from './types.js';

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
  /** Which values were sampled (1) rather than taken from a sub-block's centre (0); absent: all sampled. */
  sampled?: Uint8Array;
}

/** The blocks that may hold surface, by linear block index. */
export type BlockMap = Map<number, Block>;

export const blockIndex = (g: Grid, bx: number, by: number, bz: number): number =>
  bx + g.blocks[0] * (by + g.blocks[1] * bz);

/** Stops with MeshError('cancelled') once the signal is aborted. */
export function checkAborted(signal: AbortSignal | undefined): void {
  if (signal?.aborted) throw new MeshError('cancelled', 'Meshing was cancelled.');
}
