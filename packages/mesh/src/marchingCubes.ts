import { findCrossings, findSurfaceCells } from './cells.js';
import type { RawMesh } from './dualContour.js';
import { BLOCK, type BlockMap, type Grid } from './grid.js';
import { hermiteData, type PointField } from './hermite.js';

/**
 * Marching cubes (Lorensen & Cline 1987, "Marching cubes"), for comparison: a vertex where the
 * surface crosses each grid edge, and each cell's loops (cube.ts, the same topology as dual
 * contouring) fanned into triangles. Vertices lie on grid edges, so edges and corners of the shape
 * that fall inside a cell are cut off.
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
        for (let i = 1; i + 1 < ids.length; i++) triangles.push(ids[0], ids[i], ids[i + 1]);
      }
    }
  }
  return { positions: h.positions, indices: Uint32Array.from(triangles) };
}
