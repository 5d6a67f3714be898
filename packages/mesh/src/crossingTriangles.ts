import { trianglesCross } from './triangleOverlap.js';

/**
 * Where the triangles lie: triangle t comes from crossing source[t], and every vertex of that
 * crossing's polygon lies in one of its four cells (closed): loop vertices in their loop's cell,
 * face vertices on the face between two of them, the crossing on their common edge.
 */
export interface TrianglePlaces {
  source: Int32Array;
  /** The four cells (any numbering) around each crossing's grid edge. */
  cellsOf: Int32Array;
  /** How many cell numbers there are. */
  cells: number;
}

/**
 * The triangles that pass through another triangle with which they share no vertex (Moller's test,
 * triangleOverlap.ts). Each triangle lies in the union of its crossing's four cells, so two that
 * cross share a cell: a proper crossing has a stretch of positive length in both, and where that
 * stretch lies on a face between a cell of one and a cell of the other only, each triangle stays on
 * its own side of that face and they only touch. So only the triangles listed in one cell are
 * compared (a bucket grid given by the mesh itself, no hashing of float boxes: a cell holds a
 * dozen triangles). With `only`, pairs in which neither triangle is flagged are skipped (a repair
 * round re-checks the triangles around the vertices it moved). Returns a flag per triangle.
 */
export function crossingTriangles(
  positions: Float32Array,
  indices: Uint32Array,
  places: TrianglePlaces,
  cell: number,
  only?: Uint8Array,
): Uint8Array {
  const count = indices.length / 3;
  const { source, cellsOf } = places;
  const start = new Int32Array(places.cells + 1);
  for (let t = 0; t < count; t++) {
    if (only && !only[t]) continue;
    for (let q = 0; q < 4; q++) start[cellsOf[4 * source[t] + q] + 1]++;
  }
  // With `only`, the flagged triangles' cells hold everything that can meet them.
  if (only) {
    for (let t = 0; t < count; t++) {
      if (only[t]) continue;
      for (let q = 0; q < 4; q++) {
        const c = cellsOf[4 * source[t] + q];
        if (start[c + 1] > 0) start[c + 1]++;
      }
    }
  }
  for (let c = 0; c < places.cells; c++) start[c + 1] += start[c];
  const fill = start.slice(0, places.cells);
  const entries = new Int32Array(start[places.cells]);
  for (let t = 0; t < count; t++) {
    for (let q = 0; q < 4; q++) {
      const c = cellsOf[4 * source[t] + q];
      if (fill[c] < start[c + 1]) entries[fill[c]++] = t;
    }
  }
  const box = triangleBoxes(positions, indices);
  const eps = 1e-7 * cell;
  const out = new Uint8Array(count);
  for (let c = 0; c < places.cells; c++)
    for (let m = start[c]; m < start[c + 1]; m++) {
      const s = entries[m];
      for (let n = m + 1; n < start[c + 1]; n++) {
        const t = entries[n];
        if ((only && !only[s] && !only[t]) || (out[s] && out[t])) continue;
        if (!boxesMeet(box, s, t) || shareVertex(indices, s, t)) continue;
        // Each pair once: in the first cell the two share.
        if (firstShared(cellsOf, source[s], source[t]) !== c) continue;
        const [a0, a1, a2] = [3 * indices[3 * s], 3 * indices[3 * s + 1], 3 * indices[3 * s + 2]];
        const [b0, b1, b2] = [3 * indices[3 * t], 3 * indices[3 * t + 1], 3 * indices[3 * t + 2]];
        if (trianglesCross(positions, a0, a1, a2, b0, b1, b2, eps)) out[s] = out[t] = 1;
      }
    }
  return out;
}

/** Each triangle's box: min xyz, max xyz. */
function triangleBoxes(p: Float32Array, indices: Uint32Array): Float32Array {
  const count = indices.length / 3;
  const out = new Float32Array(6 * count);
  for (let t = 0; t < count; t++) {
    const a = 3 * indices[3 * t];
    const b = 3 * indices[3 * t + 1];
    const c = 3 * indices[3 * t + 2];
    for (let k = 0; k < 3; k++) {
      const x0 = p[a + k];
      const x1 = p[b + k];
      const x2 = p[c + k];
      out[6 * t + k] = x0 < x1 ? (x0 < x2 ? x0 : x2) : x1 < x2 ? x1 : x2;
      out[6 * t + 3 + k] = x0 > x1 ? (x0 > x2 ? x0 : x2) : x1 > x2 ? x1 : x2;
    }
  }
  return out;
}

/** Whether the two triangles' boxes overlap (a coarse test; Moller's test decides). */
function boxesMeet(box: Float32Array, s: number, t: number): boolean {
  for (let k = 0; k < 3; k++)
    if (box[6 * s + k] > box[6 * t + 3 + k] || box[6 * t + k] > box[6 * s + 3 + k]) return false;
  return true;
}

function shareVertex(indices: Uint32Array, s: number, t: number): boolean {
  for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) if (indices[3 * s + i] === indices[3 * t + j]) return true;
  return false;
}

/** The lowest-numbered cell that two crossings' cell lists share. */
function firstShared(cellsOf: Int32Array, a: number, b: number): number {
  let best = Infinity;
  for (let i = 0; i < 4; i++)
    for (let j = 0; j < 4; j++)
      if (cellsOf[4 * a + i] === cellsOf[4 * b + j] && cellsOf[4 * a + i] < best) best = cellsOf[4 * a + i];
  return best;
}
