import type { Crossings } from './cells.js';
import { boxDistance, type Grid } from './grid.js';
import type { FieldSampler } from './types.js';

/** Distances at arbitrary points, clipped by the grid's box like the grid samples. */
export type PointField = (points: Float64Array) => Promise<Float64Array>;

/** Points through the sampler's samplePoints, or one-point grids where it has none. */
export function pointField(g: Grid, sampler: FieldSampler): PointField {
  return async (points) => {
    const n = points.length / 3;
    const out = new Float64Array(n);
    if (sampler.samplePoints) await sampler.samplePoints(points, out);
    else {
      const one = new Float32Array(1);
      for (let i = 0; i < n; i++) {
        await sampler.sample([points[3 * i], points[3 * i + 1], points[3 * i + 2]], g.step, [1, 1, 1], one);
        out[i] = one[0];
      }
    }
    for (let i = 0; i < n; i++) {
      const d = boxDistance(g.box, points[3 * i], points[3 * i + 1], points[3 * i + 2]);
      const v = out[i];
      out[i] = v !== v ? Math.abs(d) + g.step : Math.max(v, d);
    }
    return out;
  };
}

/** Where the surface crosses each listed edge, and its unit normal there. */
export interface Hermite {
  positions: Float64Array;
  normals: Float64Array;
}

/**
 * Locates each crossing by linear interpolation of the end distances, then one false-position step
 * (one more distance a crossing) for fields that are not linear along the edge; normals are the
 * field's gradient by the tetrahedral difference (Quilez, "normals for an SDF"), four distances a
 * point, at a small fraction of a cell so that a point near a box edge sees only its own face.
 */
export async function hermiteData(g: Grid, x: Crossings, field: PointField, withNormals = true): Promise<Hermite> {
  const n = x.count;
  const positions = new Float64Array(3 * n);
  const t0 = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    const d0 = x.ends[2 * i];
    const d1 = x.ends[2 * i + 1];
    t0[i] = d0 / (d0 - d1);
    placeOnEdge(g, x, i, t0[i], positions);
  }
  const mid = await field(positions);
  for (let i = 0; i < n; i++) {
    const d0 = x.ends[2 * i];
    const d1 = x.ends[2 * i + 1];
    const dm = mid[i];
    const t = t0[i];
    // Keep the half of the edge whose ends differ in sign, and interpolate in it again.
    const refined = dm < 0 === d0 < 0 ? t + (1 - t) * (dm / (dm - d1)) : t * (d0 / (d0 - dm));
    if (Number.isFinite(refined)) placeOnEdge(g, x, i, Math.min(1, Math.max(0, refined)), positions);
  }
  return { positions, normals: withNormals ? await gradients(positions, g.step * 1e-3, field) : new Float64Array(0) };
}

function placeOnEdge(g: Grid, x: Crossings, i: number, t: number, out: Float64Array): void {
  const a = x.axis[i];
  for (let c = 0; c < 3; c++) out[3 * i + c] = g.origin[c] + (x.start[3 * i + c] + (c === a ? t : 0)) * g.step;
}

const TETRA = [
  [1, -1, -1],
  [-1, -1, 1],
  [-1, 1, -1],
  [1, 1, 1],
];

/** Unit gradients at the points (zero where the field is flat there). */
export async function gradients(points: Float64Array, h: number, field: PointField): Promise<Float64Array> {
  const n = points.length / 3;
  const probes = new Float64Array(12 * n);
  for (let i = 0; i < n; i++)
    for (let k = 0; k < 4; k++) for (let c = 0; c < 3; c++) probes[12 * i + 3 * k + c] = points[3 * i + c] + TETRA[k][c] * h;
  const d = await field(probes);
  const out = new Float64Array(3 * n);
  for (let i = 0; i < n; i++) {
    let gx = 0;
    let gy = 0;
    let gz = 0;
    for (let k = 0; k < 4; k++) {
      const v = d[4 * i + k];
      gx += TETRA[k][0] * v;
      gy += TETRA[k][1] * v;
      gz += TETRA[k][2] * v;
    }
    const len = Math.hypot(gx, gy, gz);
    if (len > 0) {
      out[3 * i] = gx / len;
      out[3 * i + 1] = gy / len;
      out[3 * i + 2] = gz / len;
    }
  }
  return out;
}
