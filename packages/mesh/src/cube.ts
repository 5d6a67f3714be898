/**
 * One grid cell's surface topology: the loops in which the surface crosses the cell's 12 edges, as
 * marching cubes would polygonise it, computed from the corner signs and, on a face whose diagonal
 * corners share a sign, the asymptotic decider (Nielson & Hamann 1991, "The asymptotic decider").
 * Both cells that share a face take the same decision from the same four values, so the loops of
 * neighbouring cells meet, which makes both the marching-cubes surface and its dual (one vertex a
 * loop, as in Schaefer, Ju & Warren 2007, "Manifold dual contouring") closed. Built by tracing the
 * loops, not from a copied table.
 *
 * Corner c = x + 2y + 4z. Edge along axis a with the other two coordinates (u, v) (for a = 0 they
 * are y, z; a = 1: x, z; a = 2: x, y) has id 4a + u + 2v. Face of axis a on side s has id 2a + s.
 */

/** Corner at each end of every edge: [low, high] along the edge's axis. */
export const EDGE_CORNERS: readonly (readonly [number, number])[] = Array.from({ length: 12 }, (_, e) => {
  const axis = e >> 2;
  const u = e & 1;
  const v = (e >> 1) & 1;
  const others = [0, 1, 2].filter((x) => x !== axis);
  const low = (u << others[0]) | (v << others[1]);
  return [low, low | (1 << axis)] as const;
});

const cornerPos = (c: number): [number, number, number] => [c & 1, (c >> 1) & 1, (c >> 2) & 1];

/** The four corners of each face in cyclic order. */
const FACE_CORNERS: readonly number[][] = Array.from({ length: 6 }, (_, f) => {
  const axis = f >> 1;
  const side = f & 1;
  const [a, b] = [0, 1, 2].filter((x) => x !== axis);
  return [0, 1, 3, 2].map((k) => (side << axis) | ((k & 1) << a) | (((k >> 1) & 1) << b));
});

/** The edges of a face: those whose both corners are on it. */
const FACE_EDGES: readonly number[][] = FACE_CORNERS.map((cs) =>
  EDGE_CORNERS.map((_, e) => e).filter((e) => cs.includes(EDGE_CORNERS[e][0]) && cs.includes(EDGE_CORNERS[e][1])),
);

/** How a cell's surface crosses it: loops of edges, each in order, oriented outwards. */
export interface CellTopology {
  /** Loop (0..) that each edge belongs to, or -1 where the surface does not cross it. */
  loopOf: Int8Array;
  /** Each loop's edges in order; right-handed about the outward normal (towards positive distance). */
  loops: number[][];
  /** Whether a loop runs across one face twice (see multiEdges.ts). */
  crossesFaceTwice: boolean;
}

/** Whether each face's inside corners are joined across it (bit f): the asymptotic decider's answer. */
export function faceJoins(values: ArrayLike<number>, inside: number): number {
  let bits = 0;
  for (let f = 0; f < 6; f++) {
    const [c0, c1, c2, c3] = FACE_CORNERS[f];
    const s0 = (inside >> c0) & 1;
    // Ambiguous: diagonal corners alike, neighbours different.
    if (s0 !== ((inside >> c2) & 1) || s0 === ((inside >> c1) & 1)) continue;
    const a = values[c0];
    const b = values[c1];
    const c = values[c2];
    const d = values[c3];
    // The bilinear interpolant's value at its saddle point: (ac - bd) / (a + c - b - d).
    const saddle = (a * c - b * d) / (a + c - b - d);
    if (saddle < 0) bits |= 1 << f;
  }
  return bits;
}

const cache = new Map<number, CellTopology>();

/** The topology for the inside corners (bit c set: corner c has distance < 0) and the face decisions. */
export function cellTopology(inside: number, joins: number): CellTopology {
  const key = inside | (joins << 8);
  let t = cache.get(key);
  if (!t) cache.set(key, (t = traceLoops(inside, joins)));
  return t;
}

function traceLoops(inside: number, joins: number): CellTopology {
  const isIn = (c: number) => ((inside >> c) & 1) === 1;
  const crossed = (e: number) => isIn(EDGE_CORNERS[e][0]) !== isIn(EDGE_CORNERS[e][1]);
  const mid = (e: number) => {
    const [a, b] = EDGE_CORNERS[e].map(cornerPos);
    return [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2];
  };
  const next = new Int8Array(12).fill(-1);
  for (let f = 0; f < 6; f++) {
    const edges = FACE_EDGES[f].filter(crossed);
    for (const [a, b] of pairOnFace(f, edges, isIn, ((joins >> f) & 1) === 1)) {
      // Orient a -> b so that the inside lies on the right seen from outside the cell: then each
      // loop turns right-handed about the outward normal.
      const axis = f >> 1;
      const out = [0, 0, 0];
      out[axis] = (f & 1) === 1 ? 1 : -1;
      const [c0, c1] = EDGE_CORNERS[a];
      const cin = cornerPos(isIn(c0) ? c0 : c1);
      const ma = mid(a);
      const mb = mid(b);
      const d = [mb[0] - ma[0], mb[1] - ma[1], mb[2] - ma[2]];
      const r = [cin[0] - ma[0], cin[1] - ma[1], cin[2] - ma[2]];
      const cross = [d[1] * r[2] - d[2] * r[1], d[2] * r[0] - d[0] * r[2], d[0] * r[1] - d[1] * r[0]];
      const left = cross[0] * out[0] + cross[1] * out[1] + cross[2] * out[2] > 0;
      if (left) next[b] = a;
      else next[a] = b;
    }
  }
  const loopOf = new Int8Array(12).fill(-1);
  const loops: number[][] = [];
  for (let e = 0; e < 12; e++) {
    if (next[e] < 0 || loopOf[e] >= 0) continue;
    const loop: number[] = [];
    for (let x = e; loopOf[x] < 0; x = next[x]) {
      loopOf[x] = loops.length;
      loop.push(x);
    }
    loops.push(loop);
  }
  // A face with four crossed edges carries two segments; one loop may hold both.
  const crossesFaceTwice = FACE_EDGES.some((edges) => {
    const on = edges.filter((e) => loopOf[e] >= 0);
    return on.length === 4 && new Set(on.map((e) => loopOf[e])).size === 1;
  });
  return { loopOf, loops, crossesFaceTwice };
}

/** Pairs a face's crossed edges into segments: two make one; four make two, cutting off the corners that are not joined. */
function pairOnFace(f: number, edges: number[], isIn: (c: number) => boolean, joinInside: boolean): [number, number][] {
  if (edges.length === 2) return [[edges[0], edges[1]]];
  if (edges.length !== 4) return [];
  // Each segment cuts off one corner: the outside ones where inside corners join, else the inside ones.
  const cutInside = !joinInside;
  const pairs: [number, number][] = [];
  for (const c of FACE_CORNERS[f]) {
    if (isIn(c) !== cutInside) continue;
    const [a, b] = edges.filter((e) => EDGE_CORNERS[e].includes(c));
    pairs.push([a, b]);
  }
  return pairs;
}
