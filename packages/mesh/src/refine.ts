import type { Crossings, SurfaceCells } from './cells.js';
import { crossingTriangles } from './crossingTriangles.js';
import type { Grid } from './grid.js';
import type { PointField } from './hermite.js';
import { ontoFaceCurve, pullOntoFaces } from './surfacePoints.js';
import { edgeKey, segmentPartner } from './multiEdges.js';

/** The mesh as untangle left it: positions, triangles, and which crossing's polygon each triangle came from. */
export interface Tangled {
  positions: Float64Array;
  indices: Uint32Array;
  source: Int32Array;
  /** Triangles still passing through others. */
  flagged: Uint8Array;
}

/** What refine needs beside the mesh. */
export interface Polygons {
  /** Each crossing's four loops (loopsAround's order). */
  quads: Int32Array;
  /** Each crossing's quad with splitMultiEdges' face vertices (empty when it added none). */
  polygons: number[][];
  /** Vertices below this number are loop vertices; the rest were added on faces. */
  loopCount: number;
  crossingAt: Float64Array;
  /** splitMultiEdges' face vertices where they were made, on their faces (untangle may have moved them off). */
  faceAt: number[];
  /** The four cells around each crossing (numbered 0..cells-1), for crossingTriangles. */
  cellsOf: Int32Array;
  cells: number;
  /** The plain quads' triangles (6 indices a crossing), whose diagonals untangle chose. */
  plain: Uint32Array;
}

/** Refinement rounds at most; each one refines the polygons of the triangles still crossing. */
const ROUNDS = 8;

/**
 * The last resort after untangle, where no vertex position clears the crossing (detail finer than
 * a cell): the polygons of the crossing triangles are cut so that every triangle lies within one
 * cell. A refined crossing's polygon is fanned about its crossing point (which lies on the grid edge,
 * on the surface), and each of its sides gets a vertex on the cell face between its two loops (the
 * middle of the face segment's two crossings, pulled onto the surface within the face), shared with
 * the neighbouring polygon across that face. A triangle (loop vertex, face vertex, crossing) lies in
 * its loop's cell, so triangles of different cells only meet on the faces between them, where they
 * share the segment's vertices: the surface becomes marching cubes' loops fanned from the loop
 * vertices, still closed and manifold (every new vertex splits edges of exactly two polygons).
 * Rounds repeat for triangles of unrefined neighbours that still cross. Returns the refined mesh.
 */
export async function refine(
  g: Grid,
  cells: SurfaceCells,
  x: Crossings,
  mesh: Tangled,
  p: Polygons,
  field: PointField,
): Promise<{ positions: Float64Array; indices: Uint32Array; crossing: number }> {
  const count = x.count;
  // The face vertex on each of a crossing's four sides (-1: none), from splitMultiEdges first.
  const side = new Int32Array(4 * count).fill(-1);
  if (p.polygons.length > 0)
    p.polygons.forEach((ring, n) => {
      for (let i = 0, q = -1; i < ring.length; i++) {
        if (ring[i] < p.loopCount) q++;
        else side[4 * n + q] = ring[i];
      }
    });
  const centre = new Int32Array(count).fill(-1);
  let positions = mesh.positions;
  let indices = mesh.indices;
  let source = mesh.source;
  let flagged = mesh.flagged;
  let crossingOf: Map<number, number> | null = null;
  for (let round = 0; round < ROUNDS; round++) {
    const todo = new Set<number>();
    for (let t = 0; t < flagged.length; t++) if (flagged[t] && centre[source[t]] < 0) todo.add(source[t]);
    if (todo.size === 0) break;
    crossingOf ??= crossingsByEdge(g, x);
    const changed = new Uint8Array(count);
    const newFaces: number[] = [];
    const newAt: number[] = [];
    const newEnds: number[] = [];
    let next = positions.length / 3;
    const grown: number[] = [];
    for (const n of todo) {
      changed[n] = 1;
      centre[n] = next++;
      grown.push(p.crossingAt[3 * n], p.crossingAt[3 * n + 1], p.crossingAt[3 * n + 2]);
      for (let q = 0; q < 4; q++) {
        const { key, face } = segmentPartner(g, cells, x, n, q);
        const m = crossingOf.get(key)!;
        const made = side[4 * n + q];
        if (made >= 0) {
          // Back onto its face: off it, two such vertices of one face can pass each other.
          const k = made - p.loopCount;
          if (k < p.faceAt.length / 3) for (let c = 0; c < 3; c++) positions[3 * made + c] = p.faceAt[3 * k + c];
          changed[m] = 1;
          continue;
        }
        const a = p.quads[4 * n + q];
        const b = p.quads[4 * n + ((q + 1) % 4)];
        const v = next++;
        side[4 * n + q] = v;
        for (let r = 0; r < 4; r++) {
          const c = p.quads[4 * m + r];
          const d = p.quads[4 * m + ((r + 1) % 4)];
          if ((c === a && d === b) || (c === b && d === a)) side[4 * m + r] = v;
        }
        changed[m] = 1;
        for (let c = 0; c < 3; c++) grown.push((p.crossingAt[3 * n + c] + p.crossingAt[3 * m + c]) / 2);
        newAt.push(v);
        newFaces.push(...face);
        for (const k of [n, m]) newEnds.push(p.crossingAt[3 * k], p.crossingAt[3 * k + 1], p.crossingAt[3 * k + 2]);
      }
    }
    const bigger = new Float64Array(3 * next);
    bigger.set(positions);
    bigger.set(grown, positions.length);
    // The face vertices onto the surface, within their faces.
    const onFaces: number[] = [];
    for (const v of newAt) onFaces.push(bigger[3 * v], bigger[3 * v + 1], bigger[3 * v + 2]);
    await pullOntoFaces(g, onFaces, newFaces, field);
    await ontoFaceCurve(g, onFaces, newFaces, newEnds, field, 0.02 * g.step);
    newAt.forEach((v, i) => bigger.set(onFaces.slice(3 * i, 3 * i + 3), 3 * v));
    positions = bigger;
    ({ indices, source } = triangulate(p, side, centre));
    const near = new Uint8Array(indices.length / 3);
    for (let t = 0; t < near.length; t++) near[t] = changed[source[t]];
    const places = { source, cellsOf: p.cellsOf, cells: p.cells };
    flagged = crossingTriangles(Float32Array.from(positions), indices, places, g.step, near);
  }
  let crossing = 0;
  for (let t = 0; t < flagged.length; t++) crossing += flagged[t];
  return { positions, indices, crossing };
}

function crossingsByEdge(g: Grid, x: Crossings): Map<number, number> {
  const out = new Map<number, number>();
  for (let i = 0; i < x.count; i++)
    out.set(edgeKey(g, x.start[3 * i], x.start[3 * i + 1], x.start[3 * i + 2], x.axis[i]), i);
  return out;
}

/**
 * Each crossing's polygon (its quad with the face vertices on its sides) as triangles: fanned about
 * its crossing point where refined, from its first face vertex where it has one, else the plain quad's.
 */
function triangulate(p: Polygons, side: Int32Array, centre: Int32Array): { indices: Uint32Array; source: Int32Array } {
  const out: number[] = [];
  const from: number[] = [];
  const ring: number[] = [];
  for (let n = 0; n < p.quads.length / 4; n++) {
    ring.length = 0;
    for (let q = 0; q < 4; q++) {
      ring.push(p.quads[4 * n + q]);
      if (side[4 * n + q] >= 0) ring.push(side[4 * n + q]);
    }
    if (centre[n] >= 0) {
      for (let k = 0; k < ring.length; k++) out.push(ring[k], ring[(k + 1) % ring.length], centre[n]);
      for (let k = 0; k < ring.length; k++) from.push(n);
    } else if (ring.length > 4) {
      const s = ring.findIndex((v) => v >= p.loopCount);
      for (let k = 1; k + 1 < ring.length; k++) {
        out.push(ring[s], ring[(s + k) % ring.length], ring[(s + k + 1) % ring.length]);
        from.push(n);
      }
    } else {
      for (let k = 0; k < 6; k++) out.push(p.plain[6 * n + k]);
      from.push(n, n);
    }
  }
  return { indices: Uint32Array.from(out), source: Int32Array.from(from) };
}
