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
  /** |distance| at each crossing (0 where it converged, the last one measured otherwise). */
  residuals: Float64Array;
}

/** Rounds of root refinement at most; most crossings of an exact distance stop after one or two. */
const ROUNDS = 6;

/**
 * Locates each crossing by false position with the Illinois step (Dowell & Jarratt 1971, "A
 * modified regula falsi method") from the edge's end distances, one batch of distances a round for
 * the crossings not yet within 1e-4 cell: a field with a kink along the edge (a box's edge, a
 * union) is not linear there, and interpolating once puts the crossing off the surface. Normals are
 * the field's gradient by forward differences from the crossing's last distance (forwardGradients).
 */
export async function hermiteData(g: Grid, x: Crossings, field: PointField, withNormals = true): Promise<Hermite> {
  const n = x.count;
  const positions = new Float64Array(3 * n);
  // Bracket [lo, hi] along the edge (0..1) with distances of opposite signs, and the last estimate.
  const lo = new Float64Array(n);
  const hi = new Float64Array(n).fill(1);
  const flo = new Float64Array(n);
  const fhi = new Float64Array(n);
  const t = new Float64Array(n);
  /** Which end the last round moved (-1 lo, 1 hi, 0 none), for the Illinois halving. */
  const side = new Int8Array(n);
  // The place of least |distance| measured so far inside the edge (the Illinois step halves the stored end values).
  const bestT = new Float64Array(n);
  const bestF = new Float64Array(n);
  let open: number[] = [];
  for (let i = 0; i < n; i++) {
    flo[i] = x.ends[2 * i];
    fhi[i] = x.ends[2 * i + 1];
    bestF[i] = Infinity;
    t[i] = flo[i] / (flo[i] - fhi[i]);
    placeOnEdge(g, x, i, t[i], positions);
    open.push(i);
  }
  const tolerance = 1e-4 * g.step;
  const residuals = new Float64Array(n);
  // The signed distance where each crossing ends up, for the gradient's differences.
  const at = new Float64Array(n);
  const bestD = new Float64Array(n);
  for (let round = 0; round < ROUNDS && open.length > 0; round++) {
    const pts = new Float64Array(3 * open.length);
    open.forEach((i, k) => pts.set(positions.subarray(3 * i, 3 * i + 3), 3 * k));
    const d = await field(pts);
    const next: number[] = [];
    open.forEach((i, k) => {
      const dm = d[k];
      residuals[i] = Math.abs(dm);
      if (Math.abs(dm) < bestF[i]) {
        bestF[i] = Math.abs(dm);
        bestD[i] = dm;
        bestT[i] = t[i];
      }
      if (!(Math.abs(dm) > tolerance)) {
        residuals[i] = 0;
        at[i] = dm;
        return;
      }
      if (dm < 0 === flo[i] < 0) {
        lo[i] = t[i];
        flo[i] = dm;
        if (side[i] === -1) fhi[i] /= 2;
        side[i] = -1;
      } else {
        hi[i] = t[i];
        fhi[i] = dm;
        if (side[i] === 1) flo[i] /= 2;
        side[i] = 1;
      }
      const guess = lo[i] + (hi[i] - lo[i]) * (flo[i] / (flo[i] - fhi[i]));
      t[i] = Number.isFinite(guess) ? Math.min(hi[i], Math.max(lo[i], guess)) : (lo[i] + hi[i]) / 2;
      placeOnEdge(g, x, i, t[i], positions);
      next.push(i);
    });
    open = next;
  }
  // Those still open (a field that runs along the edge close to zero converges slowly) take the best place measured.
  for (const i of open) {
    placeOnEdge(g, x, i, bestT[i], positions);
    residuals[i] = bestF[i];
    at[i] = bestD[i];
  }
  return {
    positions,
    normals: withNormals ? await forwardGradients(positions, at, g.step * 1e-3, field) : new Float64Array(0),
    residuals,
  };
}

/**
 * Unit gradients at points whose distances `d` are known, by forward differences (three more
 * distances a point, where the tetrahedral difference takes four: the crossings are most of a
 * mesh's distances). The step h is a small fraction of a cell, so the O(h) error is far below the
 * QEF's needs, and a point near a box edge still sees only its own face.
 */
async function forwardGradients(
  points: Float64Array,
  d: Float64Array,
  h: number,
  field: PointField,
): Promise<Float64Array> {
  const n = points.length / 3;
  const probes = new Float64Array(9 * n);
  for (let i = 0; i < n; i++)
    for (let k = 0; k < 3; k++)
      for (let c = 0; c < 3; c++) probes[9 * i + 3 * k + c] = points[3 * i + c] + (c === k ? h : 0);
  const f = await field(probes);
  const out = new Float64Array(3 * n);
  for (let i = 0; i < n; i++) {
    const gx = f[3 * i] - d[i];
    const gy = f[3 * i + 1] - d[i];
    const gz = f[3 * i + 2] - d[i];
    const len = Math.hypot(gx, gy, gz);
    if (len > 0) {
      out[3 * i] = gx / len;
      out[3 * i + 1] = gy / len;
      out[3 * i + 2] = gz / len;
    }
  }
  return out;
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
  return (await gradientsWithLength(points, h, field)).normals;
}

/** Unit gradients and the gradients' lengths. */
export async function gradientsWithLength(
  points: Float64Array,
  h: number,
  field: PointField,
): Promise<{ normals: Float64Array; lengths: Float64Array }> {
  const n = points.length / 3;
  const probes = new Float64Array(12 * n);
  for (let i = 0; i < n; i++)
    for (let k = 0; k < 4; k++)
      for (let c = 0; c < 3; c++) probes[12 * i + 3 * k + c] = points[3 * i + c] + TETRA[k][c] * h;
  const d = await field(probes);
  const out = new Float64Array(3 * n);
  const lengths = new Float64Array(n);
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
    // The tetrahedral sum is 4 h times the gradient.
    lengths[i] = len / (4 * h);
    if (len > 0) {
      out[3 * i] = gx / len;
      out[3 * i + 1] = gy / len;
      out[3 * i + 2] = gz / len;
    }
  }
  return { normals: out, lengths };
}
