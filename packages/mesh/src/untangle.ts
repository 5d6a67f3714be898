import { crossingTriangles } from './crossingTriangles.js';
import type { Grid } from './grid.js';
import type { Hermite, PointField } from './hermite.js';
import type { QefSet } from './qef.js';

/** What untangle needs to know about the loops' vertices. */
export interface LoopVertices {
  /** Vertices 0..count-1 are the loops'; the rest are splitMultiEdges' face vertices. */
  count: number;
  qefs: QefSet;
  /** Low corner of each loop's cell (xyz per loop). */
  cellLow: Float64Array;
  /** Each crossing's four loops (loopsAround's order). */
  quads: Int32Array;
  hermite: Hermite;
  /** For each face vertex, the two loop vertices it stands between. */
  between: number[];
  /** The four cells around each crossing (numbered 0..cells-1), for crossingTriangles. */
  cellsOf: Int32Array;
  cells: number;
}

/** Triangles, and the crossing whose polygon each came from. */
export interface Triangles {
  indices: Uint32Array;
  source: Int32Array;
}

/** Repair rounds at most; each moves only the vertices of triangles still crossing others. */
const ROUNDS = 10;

/**
 * Where detail is finer than a cell, a QEF vertex or the Newton pull that put it on the surface
 * can land beyond a neighbouring sheet of the surface, and triangles of non-adjacent quads then pass
 * through each other. Each round finds such triangles (crossingTriangles) and moves the loop
 * vertices of those triangles a step back towards marching cubes: first to the loop's "net point"
 * (its crossings' mass point moved along their mean normal onto the surface, inside the cell, as in
 * surface nets: Gibson 1998, "Constrained elastic surface nets"), then, where that is off the
 * surface or still crossing, to the loop's crossing nearest its mass point (a marching-cubes vertex). Sharp corners of clean cells never move.
 * `triangulate` recomputes the triangles (the quad diagonals depend on the positions). Returns the
 * final triangles, those still crossing and their number.
 */
export async function untangle(
  g: Grid,
  positions: Float64Array,
  loops: LoopVertices,
  field: PointField,
  triangulate: () => Triangles,
): Promise<Triangles & { flagged: Uint8Array; crossing: number }> {
  let { indices, source } = triangulate();
  // Checked as written out: float32 rounding alone can push two nearly touching triangles through each other.
  const places = (source: Int32Array) => ({ source, cellsOf: loops.cellsOf, cells: loops.cells });
  let flagged = crossingTriangles(Float32Array.from(positions), indices, places(source), g.step);
  const level = new Uint8Array(positions.length / 3);
  let normals: Float64Array | null = null;
  for (let round = 0; round < ROUNDS; round++) {
    const toNet: number[] = [];
    const toCrossing: number[] = [];
    const toMass: number[] = [];
    const faceVertices: number[] = [];
    const moved = new Uint8Array(positions.length / 3);
    for (let t = 0; t < flagged.length; t++) {
      if (!flagged[t]) continue;
      for (let c = 0; c < 3; c++) {
        const v = indices[3 * t + c];
        if (moved[v] || level[v] >= (v < loops.count ? 4 : 2)) continue;
        moved[v] = 1;
        if (v >= loops.count) {
          faceVertices.push(v);
          level[v]++;
          continue;
        }
        (level[v] === 0 ? toNet : level[v] === 1 ? toCrossing : toMass).push(v);
        level[v]++;
      }
    }
    if (toNet.length + toCrossing.length + toMass.length + faceVertices.length === 0) break;
    if (toNet.length > 0) {
      normals ??= meanNormals(loops);
      const net = await netPoints(g, toNet, loops, normals, field);
      toNet.forEach((v, i) => {
        if (net.residuals[i] <= OFF * g.step) positions.set(net.points.subarray(3 * i, 3 * i + 3), 3 * v);
        else {
          toCrossing.push(v);
          level[v] = 2;
        }
      });
    }
    moveToCrossings(toCrossing, positions, loops);
    await moveTowardsMass(g, toMass, level, positions, loops, field);
    await moveFaceVertices(g, faceVertices, level, positions, loops, field);
    ({ indices, source } = triangulate());
    const near = new Uint8Array(indices.length / 3);
    for (let t = 0; t < near.length; t++)
      near[t] = moved[indices[3 * t]] | moved[indices[3 * t + 1]] | moved[indices[3 * t + 2]];
    const again = crossingTriangles(Float32Array.from(positions), indices, places(source), g.step, near);
    // Triangles flagged before whose vertices could not move any more still cross.
    for (let t = 0; t < again.length; t++) if (flagged[t] && !near[t]) again[t] = 1;
    flagged = again;
  }
  let crossing = 0;
  for (let t = 0; t < flagged.length; t++) crossing += flagged[t];
  return { indices, source, flagged, crossing };
}

/** How far off the surface (in cells) a net point may be; further, the vertex takes a crossing instead. */
const OFF = 0.05;

/**
 * Moves each vertex to the crossing of its loop nearest to its mass point: a point on the surface
 * (where marching cubes would put a vertex), for loops whose net point is off it or still crossing.
 */
function moveToCrossings(vs: number[], positions: Float64Array, loops: LoopVertices): void {
  if (vs.length === 0) return;
  const best = new Map<number, { n: number; d: number }>();
  for (const v of vs) best.set(v, { n: -1, d: Infinity });
  const at = loops.hermite.positions;
  for (let n = 0; n < loops.quads.length / 4; n++)
    for (let q = 0; q < 4; q++) {
      const v = loops.quads[4 * n + q];
      const b = best.get(v);
      if (!b) continue;
      const m = loops.qefs.massPoint(v);
      const d = Math.hypot(at[3 * n] - m[0], at[3 * n + 1] - m[1], at[3 * n + 2] - m[2]);
      if (d < b.d) best.set(v, { n, d });
    }
  for (const [v, { n }] of best) if (n >= 0) positions.set(at.subarray(3 * n, 3 * n + 3), 3 * v);
}

/**
 * Moves each vertex halfway to its mass point (level 3), then all the way (level 4), where the new
 * place is still within ACCURATE cell of the surface: off the surface a vertex would trade one
 * defect for another, so it stays.
 */
async function moveTowardsMass(
  g: Grid,
  vs: number[],
  level: Uint8Array,
  positions: Float64Array,
  loops: LoopVertices,
  field: PointField,
): Promise<void> {
  if (vs.length === 0) return;
  const to = new Float64Array(3 * vs.length);
  vs.forEach((v, i) => {
    const m = loops.qefs.massPoint(v);
    const w = level[v] === 3 ? 0.5 : 1;
    for (let c = 0; c < 3; c++) to[3 * i + c] = positions[3 * v + c] + w * (m[c] - positions[3 * v + c]);
  });
  const d = await field(to);
  vs.forEach((v, i) => {
    if (Math.abs(d[i]) <= ACCURATE * g.step) positions.set(to.subarray(3 * i, 3 * i + 3), 3 * v);
  });
}

/**
 * Moves each face vertex a third (level 1), then two thirds (level 2), of the way towards the
 * middle of the two loop vertices it stands between, where that stays within ACCURATE cell of the
 * surface: two pairs of loops through one face segment get face vertices at one place, which pinch
 * the surface there.
 */
async function moveFaceVertices(
  g: Grid,
  vs: number[],
  level: Uint8Array,
  positions: Float64Array,
  loops: LoopVertices,
  field: PointField,
): Promise<void> {
  if (vs.length === 0) return;
  const to = new Float64Array(3 * vs.length);
  vs.forEach((v, i) => {
    const k = v - loops.count;
    const [a, b] = [loops.between[2 * k], loops.between[2 * k + 1]];
    const w = level[v] === 1 ? 1 / 3 : 1 / 2;
    for (let c = 0; c < 3; c++) {
      const mid = (positions[3 * a + c] + positions[3 * b + c]) / 2;
      to[3 * i + c] = positions[3 * v + c] + w * (mid - positions[3 * v + c]);
    }
  });
  const d = await field(to);
  vs.forEach((v, i) => {
    if (Math.abs(d[i]) <= ACCURATE * g.step) positions.set(to.subarray(3 * i, 3 * i + 3), 3 * v);
  });
}

/** The largest |distance| (cells) a repair may leave a vertex at: the mesh's accuracy promise is 0.1 cell. */
const ACCURATE = 0.08;

/** Each loop's summed crossing normals (not normalised). */
function meanNormals(loops: LoopVertices): Float64Array {
  const out = new Float64Array(3 * loops.count);
  const n = loops.hermite.normals;
  for (let i = 0; i < loops.quads.length / 4; i++)
    for (let q = 0; q < 4; q++) {
      const v = loops.quads[4 * i + q];
      for (let c = 0; c < 3; c++) out[3 * v + c] += n[3 * i + c];
    }
  return out;
}

/** Rounds of false position along each net point's line. */
const LINE_ROUNDS = 6;

/**
 * The surface point on the line through each loop's mass point along its mean normal, within its
 * cell: bracketed from the mass point and the line's two exits from the cell, then false position
 * (one batch of distances a round). Where the line does not cross the surface inside the cell,
 * the mass point. Returns the points and their |distance|.
 */
async function netPoints(
  g: Grid,
  vs: number[],
  loops: LoopVertices,
  normals: Float64Array,
  field: PointField,
): Promise<{ points: Float64Array; residuals: Float64Array }> {
  const n = vs.length;
  const base = new Float64Array(3 * n);
  const dir = new Float64Array(3 * n);
  const lo = new Float64Array(n);
  const hi = new Float64Array(n);
  vs.forEach((v, i) => {
    const m = loops.qefs.massPoint(v);
    base.set(m, 3 * i);
    const len = Math.hypot(normals[3 * v], normals[3 * v + 1], normals[3 * v + 2]) || 1;
    let t0 = -Infinity;
    let t1 = Infinity;
    for (let c = 0; c < 3; c++) {
      const d = normals[3 * v + c] / len;
      dir[3 * i + c] = d;
      if (Math.abs(d) < 1e-12) continue;
      const a = (loops.cellLow[3 * v + c] - m[c]) / d;
      const b = (loops.cellLow[3 * v + c] + g.step - m[c]) / d;
      t0 = Math.max(t0, Math.min(a, b));
      t1 = Math.min(t1, Math.max(a, b));
    }
    // A loop whose normals cancel has no line: it keeps its mass point.
    lo[i] = Number.isFinite(t0) ? Math.min(0, t0) : 0;
    hi[i] = Number.isFinite(t1) ? Math.max(0, t1) : 0;
  });
  const along = (t: ArrayLike<number>) => {
    const pts = new Float64Array(3 * n);
    for (let i = 0; i < n; i++) for (let c = 0; c < 3; c++) pts[3 * i + c] = base[3 * i + c] + t[i] * dir[3 * i + c];
    return pts;
  };
  const zero = new Float64Array(n);
  const [f0, fLo, fHi] = [await field(along(zero)), await field(along(lo)), await field(along(hi))];
  // Bracket [a, b] with fa, fb of opposite signs; where none, stay at the mass point (t = 0).
  const a = new Float64Array(n);
  const b = new Float64Array(n);
  const fa = new Float64Array(n);
  const fb = new Float64Array(n);
  const t = new Float64Array(n);
  const open: number[] = [];
  for (let i = 0; i < n; i++) {
    if (f0[i] < 0 !== fHi[i] < 0) [a[i], b[i], fa[i], fb[i]] = [0, hi[i], f0[i], fHi[i]];
    else if (f0[i] < 0 !== fLo[i] < 0) [a[i], b[i], fa[i], fb[i]] = [lo[i], 0, fLo[i], f0[i]];
    else continue;
    open.push(i);
  }
  for (let round = 0; round < LINE_ROUNDS; round++) {
    for (const i of open) t[i] = a[i] + ((b[i] - a[i]) * fa[i]) / (fa[i] - fb[i]) || (a[i] + b[i]) / 2;
    const f = await field(along(t));
    for (const i of open) {
      if (f[i] < 0 === fa[i] < 0) [a[i], fa[i]] = [t[i], f[i]];
      else [b[i], fb[i]] = [t[i], f[i]];
    }
  }
  const points = along(t);
  return { points, residuals: (await field(points)).map(Math.abs) };
}
