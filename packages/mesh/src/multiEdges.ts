import { CYCLIC, type Crossings, type SurfaceCells } from './cells.js';
import { BLOCK, blockIndex, type Grid } from './grid.js';

/** What splitMultiEdges returns. */
export interface SplitEdges {
  /** Each crossing's quad, with the new vertices inserted where they split an edge (empty when none is needed). */
  polygons: number[][];
  /** The new vertices' positions (3 numbers each), numbered from the loop count on. */
  extra: number[];
  /** Each new vertex's cell face: its axis and low corner (4 numbers each), which it stays on. */
  faces: number[];
  /** The two loop vertices each new vertex stands between (2 numbers each). */
  between: number[];
}

/**
 * Where a cell face carries two surface segments (an ambiguous face) and one loop on each side
 * passes through both, the two loops' vertices are joined by two dual edges, which an indexed mesh
 * cannot tell apart: that edge would be in four triangles. Such an edge gets one new vertex per
 * segment, at the middle of the segment's two crossings, and the quads of that segment run through
 * it (a pentagon, fanned from the new vertex), so every edge is in exactly two triangles again.
 * Returns the polygons (quads, some longer) and the new vertices' positions.
 */
export function splitMultiEdges(
  g: Grid,
  cells: SurfaceCells,
  x: Crossings,
  quads: Int32Array,
  crossingAt: Float64Array,
): SplitEdges {
  const key = (a: number, b: number) => (a < b ? a * cells.loops + b : b * cells.loops + a);
  // Only a loop that crosses one face twice can join the same two vertices twice.
  const twice = new Set<number>();
  for (const [b, tops] of cells.topology) {
    const first = cells.firstLoop.get(b)!;
    tops.forEach((t, c) => {
      if (t?.crossesFaceTwice) for (let i = 0; i < t.loops.length; i++) twice.add(first[c] + i);
    });
  }
  if (twice.size === 0) return { polygons: [], extra: [], faces: [], between: [] };
  const uses = new Map<number, number>();
  for (let n = 0; n < x.count; n++)
    for (let q = 0; q < 4; q++) {
      if (!twice.has(quads[4 * n + q])) continue;
      const k = key(quads[4 * n + q], quads[4 * n + ((q + 1) % 4)]);
      uses.set(k, (uses.get(k) ?? 0) + 1);
    }
  const polygons: number[][] = [];
  const extra: number[] = [];
  const faces: number[] = [];
  const between: number[] = [];
  /** The new vertex of each (edge pair, segment). */
  const made = new Map<string, number>();
  let crossingOf: Map<number, number> | null = null;
  for (let n = 0; n < x.count; n++) {
    const poly: number[] = [];
    for (let q = 0; q < 4; q++) {
      const a = quads[4 * n + q];
      const b = quads[4 * n + ((q + 1) % 4)];
      poly.push(a);
      if (!twice.has(a) || (uses.get(key(a, b)) ?? 0) <= 2) continue;
      if (!crossingOf) {
        crossingOf = new Map();
        for (let i = 0; i < x.count; i++)
          crossingOf.set(edgeKey(g, x.start[3 * i], x.start[3 * i + 1], x.start[3 * i + 2], x.axis[i]), i);
      }
      const mine = edgeKey(g, x.start[3 * n], x.start[3 * n + 1], x.start[3 * n + 2], x.axis[n]);
      const { key: other, face } = segmentPartner(g, cells, x, n, q);
      const id = `${key(a, b)}:${Math.min(mine, other)}:${Math.max(mine, other)}`;
      let v = made.get(id);
      if (v === undefined) {
        v = cells.loops + extra.length / 3;
        made.set(id, v);
        const m = crossingOf.get(other)!;
        for (let c = 0; c < 3; c++) extra.push((crossingAt[3 * n + c] + crossingAt[3 * m + c]) / 2);
        faces.push(...face);
        between.push(a, b);
      }
      poly.push(v);
    }
    polygons.push(poly);
  }
  return { polygons, extra, faces, between };
}

/**
 * The other crossed edge of the segment that crossing `n` lies on, on the face between its cells
 * q and q + 1 (in loopsAround's order): the neighbour of `n`'s edge in cell q's loop that lies on
 * that face, as its edgeKey, and that face.
 */
export function segmentPartner(
  g: Grid,
  cells: SurfaceCells,
  x: Crossings,
  n: number,
  q: number,
): { key: number; face: number[] } {
  const a = x.axis[n];
  const [u, v] = CYCLIC[a];
  const around = [
    [-1, -1],
    [0, -1],
    [0, 0],
    [-1, 0],
  ];
  const p = [x.start[3 * n], x.start[3 * n + 1], x.start[3 * n + 2]];
  // loopsAround swaps cells 1 and 3 when the low end is outside; undo it to find the cells.
  const order = x.lowInside[n] ? [0, 1, 2, 3] : [0, 3, 2, 1];
  const cellAt = (i: number) => {
    const c = [p[0], p[1], p[2]];
    c[u] += around[order[i]][0];
    c[v] += around[order[i]][1];
    return c;
  };
  const A = cellAt(q);
  const B = cellAt((q + 1) % 4);
  const faceAxis = [0, 1, 2].find((k) => A[k] !== B[k])!;
  const faceSide = B[faceAxis] > A[faceAxis] ? 1 : 0;
  const b = blockIndex(g, Math.floor(A[0] / BLOCK), Math.floor(A[1] / BLOCK), Math.floor(A[2] / BLOCK));
  const ci = (A[0] % BLOCK) + BLOCK * ((A[1] % BLOCK) + BLOCK * (A[2] % BLOCK));
  const t = cells.topology.get(b)![ci]!;
  const [o0, o1] = [0, 1, 2].filter((k) => k !== a);
  const edge = 4 * a + (p[o0] - A[o0]) + 2 * (p[o1] - A[o1]);
  const loop = t.loops[t.loopOf[edge]];
  const i = loop.indexOf(edge);
  const onFace = (e: number) => {
    const ax = e >> 2;
    if (ax === faceAxis) return false;
    const first = [0, 1, 2].find((k) => k !== ax);
    return (first === faceAxis ? e & 1 : (e >> 1) & 1) === faceSide;
  };
  const other = [loop[(i + 1) % loop.length], loop[(i + loop.length - 1) % loop.length]].find(onFace)!;
  const ax = other >> 2;
  const [e0, e1] = [0, 1, 2].filter((k) => k !== ax);
  const start = [A[0], A[1], A[2]];
  start[e0] += other & 1;
  start[e1] += (other >> 1) & 1;
  const low = [0, 1, 2].map((k) => g.origin[k] + (A[k] + (k === faceAxis ? faceSide : 0)) * g.step);
  return { key: edgeKey(g, start[0], start[1], start[2], ax), face: [faceAxis, ...low] };
}

/** A number for the grid edge from point (i, j, k) along `axis`. */
export function edgeKey(g: Grid, i: number, j: number, k: number, axis: number): number {
  const px = g.blocks[0] * BLOCK + 1;
  const py = g.blocks[1] * BLOCK + 1;
  return axis + 3 * (i + px * (j + py * k));
}
