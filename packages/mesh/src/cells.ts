import { cellTopology, faceJoins, type CellTopology } from './cube.js';
import { BLOCK, BLOCK_POINTS, blockIndex, type BlockMap, type Grid } from './grid.js';

/** The cells that the surface crosses, block by block, with their topology and first vertex. */
export interface SurfaceCells {
  /** Per block: for each of its BLOCK^3 cells the topology, or null where no edge is crossed. */
  topology: Map<number, (CellTopology | null)[]>;
  /** Per block: index of each crossed cell's first loop in a running count of loops (-1: none). */
  firstLoop: Map<number, Int32Array>;
  loops: number;
}

/** Crossed grid edges: each owned by the cell at its low end. */
export interface Crossings {
  count: number;
  /** Global grid point at the edge's low end (3 ints a crossing). */
  start: Int32Array;
  axis: Uint8Array;
  /** Whether the low end is inside (distance < 0). */
  lowInside: Uint8Array;
  /** Distances at the two ends. */
  ends: Float32Array;
}

const pointIndex = (l: number, j: number, k: number) => l + BLOCK_POINTS * (j + BLOCK_POINTS * k);
const cellIndex = (l: number, j: number, k: number) => l + BLOCK * (j + BLOCK * k);

/** Works out every crossed cell's loops (cube.ts) and numbers them. */
export function findSurfaceCells(blocks: BlockMap): SurfaceCells {
  const topology = new Map<number, (CellTopology | null)[]>();
  const firstLoop = new Map<number, Int32Array>();
  const corner = new Float64Array(8);
  let loops = 0;
  for (const [index, block] of blocks) {
    const tops: (CellTopology | null)[] = new Array(BLOCK ** 3).fill(null);
    const first = new Int32Array(BLOCK ** 3).fill(-1);
    const v = block.values;
    for (let k = 0; k < BLOCK; k++)
      for (let j = 0; j < BLOCK; j++)
        for (let l = 0; l < BLOCK; l++) {
          let inside = 0;
          for (let c = 0; c < 8; c++) {
            const d = v[pointIndex(l + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1))];
            corner[c] = d;
            if (d < 0) inside |= 1 << c;
          }
          if (inside === 0 || inside === 255) continue;
          const t = cellTopology(inside, faceJoins(corner, inside));
          const ci = cellIndex(l, j, k);
          tops[ci] = t;
          first[ci] = loops;
          loops += t.loops.length;
        }
    topology.set(index, tops);
    firstLoop.set(index, first);
  }
  return { topology, firstLoop, loops };
}

/** Lists the crossed edges; each grid edge belongs to the block holding its low end, so none is listed twice. */
export function findCrossings(blocks: BlockMap): Crossings {
  let cap = 1024;
  let x: Crossings = {
    count: 0,
    start: new Int32Array(3 * cap),
    axis: new Uint8Array(cap),
    lowInside: new Uint8Array(cap),
    ends: new Float32Array(2 * cap),
  };
  for (const block of blocks.values()) {
    const v = block.values;
    for (let k = 0; k < BLOCK; k++)
      for (let j = 0; j < BLOCK; j++)
        for (let l = 0; l < BLOCK; l++) {
          const d0 = v[pointIndex(l, j, k)];
          for (let a = 0; a < 3; a++) {
            const d1 = v[pointIndex(l + (a === 0 ? 1 : 0), j + (a === 1 ? 1 : 0), k + (a === 2 ? 1 : 0))];
            if (d0 < 0 === d1 < 0) continue;
            if (x.count === cap) x = grow(x, (cap *= 2));
            const n = x.count++;
            x.start[3 * n] = block.bx * BLOCK + l;
            x.start[3 * n + 1] = block.by * BLOCK + j;
            x.start[3 * n + 2] = block.bz * BLOCK + k;
            x.axis[n] = a;
            x.lowInside[n] = d0 < 0 ? 1 : 0;
            x.ends[2 * n] = d0;
            x.ends[2 * n + 1] = d1;
          }
        }
  }
  return x;
}

function grow(x: Crossings, cap: number): Crossings {
  const start = new Int32Array(3 * cap);
  start.set(x.start);
  const axis = new Uint8Array(cap);
  axis.set(x.axis);
  const lowInside = new Uint8Array(cap);
  lowInside.set(x.lowInside);
  const ends = new Float32Array(2 * cap);
  ends.set(x.ends);
  return { count: x.count, start, axis, lowInside, ends };
}

/** The other two axes of each axis, in right-handed order (u x v = the axis). */
export const CYCLIC: readonly (readonly [number, number])[] = [
  [1, 2],
  [2, 0],
  [0, 1],
];

/**
 * The four cells around crossed edge `n` in counter-clockwise order about its axis, each as the loop
 * (global loop number) that holds the edge; turning right-handed about the outward normal.
 */
export function loopsAround(g: Grid, cells: SurfaceCells, x: Crossings, n: number, out: Int32Array): void {
  const a = x.axis[n];
  const [u, v] = CYCLIC[a];
  // The edge's two other axes in cube.ts's order (ascending), which its id within a cell uses.
  const o0 = a === 0 ? 1 : 0;
  const o1 = a === 2 ? 1 : 2;
  const p0 = x.start[3 * n];
  const p1 = x.start[3 * n + 1];
  const p2 = x.start[3 * n + 2];
  const c = CELL;
  for (let q = 0; q < 4; q++) {
    c[0] = p0;
    c[1] = p1;
    c[2] = p2;
    c[u] += AROUND[2 * q];
    c[v] += AROUND[2 * q + 1];
    const b = blockIndex(g, Math.floor(c[0] / BLOCK), Math.floor(c[1] / BLOCK), Math.floor(c[2] / BLOCK));
    const ci = cellIndex(c[0] % BLOCK, c[1] % BLOCK, c[2] % BLOCK);
    // The edge inside that cell: its offsets along the two other axes.
    const edge = 4 * a + (x.start[3 * n + o0] - c[o0]) + 2 * (x.start[3 * n + o1] - c[o1]);
    out[q] = cells.firstLoop.get(b)![ci] + cells.topology.get(b)![ci]!.loopOf[edge];
  }
  // Low end outside: the outward normal points down the axis.
  if (!x.lowInside[n]) {
    const t = out[1];
    out[1] = out[3];
    out[3] = t;
  }
}

/** The four cells around an edge, as offsets along its two other axes (CYCLIC order), counter-clockwise. */
const AROUND = Int8Array.from([-1, -1, 0, -1, 0, 0, -1, 0]);
const CELL = [0, 0, 0];
