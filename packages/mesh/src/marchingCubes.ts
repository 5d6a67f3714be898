import { findCrossings, findSurfaceCells } from './cells.js';
import type { RawMesh } from './dualContour.js';
import { BLOCK, type BlockMap, type Grid } from './grid.js';
import { gradients, hermiteData, type PointField } from './hermite.js';
import { rootsInCells } from './surfacePoints.js';

/**
 * Marching cubes (Lorensen & Cline 1987, "Marching cubes"), for comparison: a vertex where the
 * surface crosses each grid edge, and each cell's loops (cube.ts, the same topology as dual
 * contouring) fanned into triangles. Vertices lie on grid edges, so edges and corners of the shape
 * that fall inside a cell are cut off. A loop that crosses one face twice is fanned from a crossing
 * off that face (or, where it has none, from a vertex of its own inside the cell): a diagonal
 * joining two crossings of that face may be drawn by the neighbour across it too, which puts one
 * edge in four triangles.
 */
export async function marchingCubes(g: Grid, blocks: BlockMap, field: PointField): Promise<RawMesh> {
  const cells = findSurfaceCells(blocks);
  const x = findCrossings(blocks);
  const h = await hermiteData(g, x, field, false);
  const points = g.cells.map((c) => c + 1);
  const key = (i: number, j: number, k: number, axis: number) => 3 * (i + points[0] * (j + points[1] * k)) + axis;
  const vertexOf = new Map<number, number>();
  for (let n = 0; n < x.count; n++)
    vertexOf.set(key(x.start[3 * n], x.start[3 * n + 1], x.start[3 * n + 2], x.axis[n]), n);
  const triangles: number[] = [];
  const centres: number[] = [];
  const [nx, ny] = g.blocks;
  for (const [b, tops] of cells.topology) {
    const bx = b % nx;
    const by = Math.floor(b / nx) % ny;
    const bz = Math.floor(b / (nx * ny));
    for (let c = 0; c < tops.length; c++) {
      const t = tops[c];
      if (!t) continue;
      const cell = [
        bx * BLOCK + (c % BLOCK),
        by * BLOCK + (Math.floor(c / BLOCK) % BLOCK),
        bz * BLOCK + Math.floor(c / (BLOCK * BLOCK)),
      ];
      for (const loop of t.loops) {
        const ids = loop.map((e) => {
          const axis = e >> 2;
          const [o0, o1] = [0, 1, 2].filter((a) => a !== axis);
          const s = [cell[0], cell[1], cell[2]];
          s[o0] += e & 1;
          s[o1] += (e >> 1) & 1;
          return vertexOf.get(key(s[0], s[1], s[2], axis))!;
        });
        // Fanned from a crossing on no face that the loop crosses twice, no diagonal joins two crossings of one face.
        const s = t.crossesFaceTwice ? fanStart(loop) : 0;
        if (s >= 0) {
          for (let i = 1; i + 1 < ids.length; i++)
            triangles.push(ids[s], ids[(s + i) % ids.length], ids[(s + i + 1) % ids.length]);
          continue;
        }
        const c = x.count + centres.length / 6;
        const m = [0, 1, 2].map((a) => ids.reduce((sum, id) => sum + h.positions[3 * id + a], 0) / ids.length);
        centres.push(...m, ...cell.map((v, a) => g.origin[a] + v * g.step));
        for (let i = 0; i < ids.length; i++) triangles.push(c, ids[i], ids[(i + 1) % ids.length]);
      }
    }
  }
  if (centres.length === 0) return { positions: h.positions, indices: Uint32Array.from(triangles) };
  const positions = new Float64Array(h.positions.length + centres.length / 2);
  positions.set(h.positions);
  positions.set(await ontoSurface(g, centres, field), h.positions.length);
  return { positions, indices: Uint32Array.from(triangles) };
}

/** The face ids (cube.ts) of the two faces each edge lies on. */
const EDGE_FACES: readonly (readonly [number, number])[] = Array.from({ length: 12 }, (_, e) => {
  const a = e >> 2;
  const [o0, o1] = [0, 1, 2].filter((k) => k !== a);
  return [2 * o0 + (e & 1), 2 * o1 + ((e >> 1) & 1)] as const;
});

/** The first position in the loop whose edge lies on no face holding four of the loop's edges; -1 if none. */
function fanStart(loop: number[]): number {
  const onFace = new Int8Array(6);
  for (const e of loop) for (const f of EDGE_FACES[e]) onFace[f]++;
  return loop.findIndex((e) => EDGE_FACES[e].every((f) => onFace[f] < 4));
}

/**
 * The loop centres onto the surface: from the crossings' mass point along the field's gradient
 * there, or an axis where that comes nearer, within the cell (rootsInCells). `centres` holds each mass point and its cell's low corner.
 */
async function ontoSurface(g: Grid, centres: number[], field: PointField): Promise<Float64Array> {
  const n = centres.length / 6;
  const base = new Float64Array(3 * n);
  const low = new Float64Array(3 * n);
  for (let i = 0; i < n; i++)
    for (let a = 0; a < 3; a++) {
      base[3 * i + a] = centres[6 * i + a];
      low[3 * i + a] = centres[6 * i + 3 + a];
    }
  // Along the gradient first; where that line meets no surface in the cell (a saddle), along the axes.
  const best = await rootsInCells(g, base, await gradients(base, g.step * 1e-3, field), low, field);
  for (let a = 0; a < 3; a++) {
    const dir = new Float64Array(3 * n);
    for (let i = 0; i < n; i++) dir[3 * i + a] = 1;
    const other = await rootsInCells(g, base, dir, low, field);
    for (let i = 0; i < n; i++)
      if (other.residuals[i] < best.residuals[i]) {
        best.residuals[i] = other.residuals[i];
        best.points.set(other.points.subarray(3 * i, 3 * i + 3), 3 * i);
      }
  }
  return best.points;
}
