import { findCrossings, findSurfaceCells, loopsAround, type Crossings } from './cells.js';
import { BLOCK, type BlockMap, type Grid } from './grid.js';
import { gradientsWithLength, hermiteData, type Hermite, type PointField } from './hermite.js';
import { pullOntoFaces } from './surfacePoints.js';
import { splitMultiEdges } from './multiEdges.js';
import { QefSet } from './qef.js';
import { refine } from './refine.js';
import { untangle, type Triangles } from './untangle.js';

/** A mesh before normals and colours: float64 positions, triangle corners. */
export interface RawMesh {
  positions: Float64Array;
  indices: Uint32Array;
}

/**
 * Dual contouring (Ju et al. 2002, "Dual contouring of Hermite data"): one vertex for each loop in
 * which the surface crosses a cell (Schaefer, Ju & Warren 2007, "Manifold dual contouring"), placed
 * by the loop's QEF so that edges and corners stay sharp, and one quad (two triangles) for each
 * crossed grid edge joining the loops of its four cells. Cells crossed in several loops get several
 * vertices, so the quads form a closed 2-manifold with the sign grid's topology; untangle then moves
 * the vertices of triangles that pass through others back towards the loops' mass points.
 */
export async function dualContour(g: Grid, blocks: BlockMap, field: PointField): Promise<RawMesh> {
  const cells = findSurfaceCells(blocks);
  const x = findCrossings(blocks);
  const h = await hermiteData(g, x, field);
  const qefs = new QefSet(cells.loops);
  const quads = new Int32Array(4 * x.count);
  const around = new Int32Array(4);
  for (let n = 0; n < x.count; n++) {
    loopsAround(g, cells, x, n, around);
    quads.set(around, 4 * n);
    const p = 3 * n;
    for (let q = 0; q < 4; q++)
      qefs.add(
        around[q],
        h.positions[p],
        h.positions[p + 1],
        h.positions[p + 2],
        h.normals[p],
        h.normals[p + 1],
        h.normals[p + 2],
      );
  }
  const placed = placeVertices(g, cells.topology, cells.firstLoop, qefs);
  const cellLow = new Float64Array(placed.length);
  // Cells numbered in the order forEachLoop visits them (it hands one corner array to a cell's loops).
  const cellOfLoop = new Int32Array(qefs.size);
  let cellCount = 0;
  let lastLow: number[] | null = null;
  forEachLoop(g, cells.topology, cells.firstLoop, (v, lo) => {
    cellLow.set(lo, 3 * v);
    if (lo !== lastLow) cellCount++;
    lastLow = lo;
    cellOfLoop[v] = cellCount - 1;
  });
  const cellsOf = new Int32Array(quads.length);
  for (let i = 0; i < quads.length; i++) cellsOf[i] = cellOfLoop[quads[i]];
  await pullOntoSurface(g, placed, cellLow, field, quads, h);
  const { polygons, extra, faces, between } = splitMultiEdges(g, cells, x, quads, h.positions);
  let positions = placed;
  let triangulate = () => triangulateQuads(quads, placed, x);
  if (extra.length > 0) {
    await pullOntoFaces(g, extra, faces, field);
    positions = new Float64Array(placed.length + extra.length);
    positions.set(placed);
    positions.set(extra, placed.length);
    triangulate = () => triangulatePolygons(polygons, quads, positions, placed.length / 3, x);
  }
  const loops = { count: qefs.size, qefs, cellLow, quads, hermite: h, between, cellsOf, cells: cellCount };
  const tangled = await untangle(g, positions, loops, field, triangulate);
  if (tangled.crossing === 0) return { positions, indices: tangled.indices };
  const plain = triangulateQuads(quads, positions, x).indices;
  const polys = {
    quads,
    polygons,
    loopCount: placed.length / 3,
    crossingAt: h.positions,
    faceAt: extra,
    plain,
    cellsOf,
    cells: cellCount,
  };
  const refined = await refine(g, cells, x, { positions, ...tangled }, polys, field);
  return { positions: refined.positions, indices: refined.indices };
}

/** Each loop's QEF minimiser, or its mass point where the minimiser leaves the loop's cell (an ill-conditioned QEF). */
function placeVertices(
  g: Grid,
  topology: Map<number, unknown[]>,
  firstLoop: Map<number, Int32Array>,
  qefs: QefSet,
): Float64Array {
  const out = new Float64Array(3 * qefs.size);
  forEachLoop(g, topology, firstLoop, (v, lo) => {
    let p = qefs.solve(v);
    const slack = 1e-6 * g.step;
    if (!p.every((c, a) => c >= lo[a] - slack && c <= lo[a] + g.step + slack)) p = qefs.massPoint(v);
    out.set(p, 3 * v);
  });
  return out;
}

/** Calls `f` with every loop's vertex number and the low corner of its cell. */
function forEachLoop(
  g: Grid,
  topology: Map<number, unknown[]>,
  firstLoop: Map<number, Int32Array>,
  f: (v: number, cellLow: [number, number, number]) => void,
): void {
  const [nx, ny] = g.blocks;
  for (const [b, first] of firstLoop) {
    const tops = topology.get(b) as ({ loops: number[][] } | null)[];
    const bx = b % nx;
    const by = Math.floor(b / nx) % ny;
    const bz = Math.floor(b / (nx * ny));
    for (let c = 0; c < first.length; c++) {
      if (first[c] < 0) continue;
      const l = c % BLOCK;
      const j = Math.floor(c / BLOCK) % BLOCK;
      const k = Math.floor(c / (BLOCK * BLOCK));
      const lo: [number, number, number] = [
        g.origin[0] + (bx * BLOCK + l) * g.step,
        g.origin[1] + (by * BLOCK + j) * g.step,
        g.origin[2] + (bz * BLOCK + k) * g.step,
      ];
      for (let i = 0; i < tops[c]!.loops.length; i++) f(first[c] + i, lo);
    }
  }
}

/** How far inside its cell (cells) a Newton step may take a vertex. */
const INSET = 0.01;

/** Newton rounds of pullOntoSurface; what is still off afterwards moves to its nearest crossing. */
const PULL_ROUNDS = 4;

/**
 * Where a field is not an exact distance (fractal estimates, smooth blends) the QEF point of a
 * curved patch, or the mass point that replaced it, can sit off the surface: Newton steps along
 * the gradient (x - f grad / |grad|^2), kept inside the cell, bring it back; a vertex still more
 * than 0.05 cell off takes the nearest of its loop's crossings, which lie on the surface. Vertices
 * on the surface already (sharp corners) do not move.
 */
async function pullOntoSurface(
  g: Grid,
  positions: Float64Array,
  cellLow: Float64Array,
  field: PointField,
  quads: Int32Array,
  h: Hermite,
): Promise<void> {
  const crossings = h.positions;
  let far: Int32Array = Int32Array.from({ length: positions.length / 3 }, (_, v) => v);
  const gather = (vs: Int32Array) => {
    const pts = new Float64Array(3 * vs.length);
    for (let i = 0; i < vs.length; i++) {
      pts[3 * i] = positions[3 * vs[i]];
      pts[3 * i + 1] = positions[3 * vs[i] + 1];
      pts[3 * i + 2] = positions[3 * vs[i] + 2];
    }
    return pts;
  };
  for (let round = 0; round <= PULL_ROUNDS && far.length > 0; round++) {
    const d = await field(gather(far));
    let kept = 0;
    const dOff = new Float64Array(far.length);
    for (let i = 0; i < far.length; i++)
      if (Math.abs(d[i]) > 0.02 * g.step) {
        dOff[kept] = d[i];
        far[kept++] = far[i];
      }
    far = far.slice(0, kept);
    if (round === PULL_ROUNDS || far.length === 0) break;
    const { normals, lengths } = await gradientsWithLength(gather(far), g.step * 1e-3, field);
    // Kept a hair inside the cell: two cells' vertices pressed onto the face between them would lay
    // their triangles flat on one another.
    const inset = INSET * g.step;
    far.forEach((v, i) => {
      const step = lengths[i] > 1e-6 ? dOff[i] / lengths[i] : 0;
      for (let c = 0; c < 3; c++) {
        const lo = cellLow[3 * v + c] + inset;
        const hi = cellLow[3 * v + c] + g.step - inset;
        positions[3 * v + c] = Math.min(hi, Math.max(lo, positions[3 * v + c] - step * normals[3 * i + c]));
      }
    });
  }
  if (far.length === 0) return;
  const d = await field(gather(far));
  // The best of its loop's crossings: least |distance| (a fractal estimate may not converge), then nearest.
  const stuck = new Map<number, { n: number; score: number }>();
  far.forEach((v, i) => {
    if (Math.abs(d[i]) > 0.05 * g.step) stuck.set(v, { n: -1, score: Infinity });
  });
  if (stuck.size === 0) return;
  for (let n = 0; n < quads.length / 4; n++)
    for (let q = 0; q < 4; q++) {
      const best = stuck.get(quads[4 * n + q]);
      if (!best) continue;
      const v = quads[4 * n + q];
      const near = Math.hypot(
        crossings[3 * n] - positions[3 * v],
        crossings[3 * n + 1] - positions[3 * v + 1],
        crossings[3 * n + 2] - positions[3 * v + 2],
      );
      const score = h.residuals[n] * 1e3 + near;
      if (score < best.score) stuck.set(v, { n, score });
    }
  for (const [v, { n }] of stuck) if (n >= 0) positions.set(crossings.subarray(3 * n, 3 * n + 3), 3 * v);
}

/**
 * Splits each quad along one diagonal: the one whose two triangles both face the way the surface
 * crosses the quad's grid edge (outwards along the edge's axis), and of two such the shorter (the
 * flatter pair on a curved surface). A diagonal whose triangle faces backwards folds the quad over,
 * which makes the surface cross itself.
 */
function triangulateQuads(quads: Int32Array, p: Float64Array, x: Crossings): Triangles {
  const n = quads.length / 4;
  const out = new Uint32Array(6 * n);
  const source = new Int32Array(2 * n);
  const dist2 = (a: number, b: number) =>
    (p[3 * a] - p[3 * b]) ** 2 + (p[3 * a + 1] - p[3 * b + 1]) ** 2 + (p[3 * a + 2] - p[3 * b + 2]) ** 2;
  /** The component along `axis` of triangle (a, b, c)'s normal, signed towards the outside. */
  const facing = (a: number, b: number, c: number, axis: number, sign: number) => {
    const u = [p[3 * b] - p[3 * a], p[3 * b + 1] - p[3 * a + 1], p[3 * b + 2] - p[3 * a + 2]];
    const v = [p[3 * c] - p[3 * a], p[3 * c + 1] - p[3 * a + 1], p[3 * c + 2] - p[3 * a + 2]];
    const i = (axis + 1) % 3;
    const j = (axis + 2) % 3;
    return sign * (u[i] * v[j] - u[j] * v[i]);
  };
  for (let i = 0; i < n; i++) {
    const [a, b, c, d] = quads.subarray(4 * i, 4 * i + 4);
    const axis = x.axis[i];
    const sign = x.lowInside[i] ? 1 : -1;
    const first = Math.min(facing(a, b, c, axis, sign), facing(a, c, d, axis, sign));
    const second = Math.min(facing(a, b, d, axis, sign), facing(b, c, d, axis, sign));
    const useFirst = first > 0 && second > 0 ? dist2(a, c) <= dist2(b, d) : first >= second;
    if (useFirst) out.set([a, b, c, a, c, d], 6 * i);
    else out.set([a, b, d, b, c, d], 6 * i);
    source[2 * i] = source[2 * i + 1] = i;
  }
  return { indices: out, source };
}

/** Quads as triangulateQuads does; a longer polygon (a quad through new vertices) fanned from its first new vertex. */
function triangulatePolygons(
  polygons: number[][],
  quads: Int32Array,
  p: Float64Array,
  firstNew: number,
  x: Crossings,
): Triangles {
  const plain = triangulateQuads(quads, p, x).indices;
  const out: number[] = [];
  const source: number[] = [];
  polygons.forEach((poly, i) => {
    if (poly.length === 4) {
      for (let k = 0; k < 6; k++) out.push(plain[6 * i + k]);
      source.push(i, i);
      return;
    }
    const s = poly.findIndex((v) => v >= firstNew);
    const ring = [...poly.slice(s), ...poly.slice(0, s)];
    for (let k = 1; k + 1 < ring.length; k++) {
      out.push(ring[0], ring[k], ring[k + 1]);
      source.push(i);
    }
  });
  return { indices: Uint32Array.from(out), source: Int32Array.from(source) };
}
