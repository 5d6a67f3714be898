import type { Grid } from './grid.js';
import { gradientsWithLength, type PointField } from './hermite.js';

/** Newton rounds of pullOntoFaces. */
const FACE_ROUNDS = 4;

/** Newton steps for the vertices splitMultiEdges adds, each kept on its cell face. */
export async function pullOntoFaces(g: Grid, extra: number[], faces: number[], field: PointField): Promise<void> {
  const p = Float64Array.from(extra);
  for (let round = 0; round < FACE_ROUNDS; round++) {
    const d = await field(p);
    const { normals, lengths } = await gradientsWithLength(p, g.step * 1e-3, field);
    for (let v = 0; v < d.length; v++) {
      const axis = faces[4 * v];
      // The gradient within the face: its component along the face's axis is dropped.
      const n = [normals[3 * v], normals[3 * v + 1], normals[3 * v + 2]];
      n[axis] = 0;
      const inPlane = Math.hypot(n[0], n[1], n[2]) * lengths[v];
      if (!(Math.abs(d[v]) > 0.02 * g.step) || !(inPlane > 1e-6)) continue;
      for (let c = 0; c < 3; c++) {
        if (c === axis) continue;
        const lo = faces[4 * v + 1 + c];
        p[3 * v + c] = Math.min(
          lo + g.step,
          Math.max(lo, p[3 * v + c] - (d[v] * n[c] * lengths[v]) / (inPlane * inPlane)),
        );
      }
    }
  }
  for (let i = 0; i < p.length; i++) extra[i] = p[i];
}

/**
 * For face vertices that pullOntoFaces left more than `off` from the surface (a sharp feature in
 * the face stalls Newton steps): the surface point on the line through the middle of the face
 * segment's two crossings, across the segment within the face. The segment cuts a corner off the
 * face and the surface's curve in the face joins the same two crossings, so the line crosses it.
 * `ends` holds each vertex's two crossings (6 numbers). Moves only vertices that come nearer the surface.
 */
export async function ontoFaceCurve(
  g: Grid,
  points: number[],
  faces: number[],
  ends: number[],
  field: PointField,
  off: number,
): Promise<void> {
  const d0 = await field(Float64Array.from(points));
  const open: number[] = [];
  for (let v = 0; v < d0.length; v++) if (Math.abs(d0[v]) > off) open.push(v);
  if (open.length === 0) return;
  const base = new Float64Array(3 * open.length);
  const dir = new Float64Array(3 * open.length);
  const low = new Float64Array(3 * open.length);
  open.forEach((v, i) => {
    const axis = faces[4 * v];
    const s = [0, 1, 2].map((c) => ends[6 * v + 3 + c] - ends[6 * v + c]);
    // In the face: the segment's direction turned by 90 degrees about the face's axis.
    const [u, w] = [(axis + 1) % 3, (axis + 2) % 3];
    dir[3 * i + u] = -s[w];
    dir[3 * i + w] = s[u];
    for (let c = 0; c < 3; c++) {
      base[3 * i + c] = (ends[6 * v + c] + ends[6 * v + 3 + c]) / 2;
      low[3 * i + c] = faces[4 * v + 1 + c];
    }
  });
  const { points: found, residuals } = await rootsInCells(g, base, dir, low, field);
  open.forEach((v, i) => {
    if (!(residuals[i] < Math.abs(d0[v]))) return;
    for (let c = 0; c < 3; c++) points[3 * v + c] = found[3 * i + c];
  });
}

/** Rounds of false position along each line of rootsInCells. */
const LINE_ROUNDS = 8;

/**
 * The surface point on each line base + t dir within the cell of low corner `low` (3 numbers a
 * line; a face's cell works too, its axis then holds still as dir has no part along it): bracketed
 * by the base and the line's exit from the cell on the side whose distance has the other sign (the
 * nearer exit where both have), then false position, one batch of distances a round (as in surface
 * nets: Gibson 1998, "Constrained elastic surface nets"). Where neither side brackets a root, the
 * base. Returns the points and their |distance|.
 */
export async function rootsInCells(
  g: Grid,
  base: Float64Array,
  dir: Float64Array,
  low: Float64Array,
  field: PointField,
): Promise<{ points: Float64Array; residuals: Float64Array }> {
  const n = base.length / 3;
  const exit = [new Float64Array(n), new Float64Array(n)];
  for (let i = 0; i < n; i++) {
    const len = Math.hypot(dir[3 * i], dir[3 * i + 1], dir[3 * i + 2]) || 1;
    let t0 = -Infinity;
    let t1 = Infinity;
    for (let c = 0; c < 3; c++) {
      dir[3 * i + c] /= len;
      const d = dir[3 * i + c];
      if (Math.abs(d) < 1e-12) continue;
      const a = (low[3 * i + c] - base[3 * i + c]) / d;
      const b = (low[3 * i + c] + g.step - base[3 * i + c]) / d;
      t0 = Math.max(t0, Math.min(a, b));
      t1 = Math.min(t1, Math.max(a, b));
    }
    exit[0][i] = Number.isFinite(t0) ? Math.min(0, t0) : 0;
    exit[1][i] = Number.isFinite(t1) ? Math.max(0, t1) : 0;
  }
  const along = (t: ArrayLike<number>) => {
    const pts = new Float64Array(3 * n);
    for (let i = 0; i < n; i++) for (let c = 0; c < 3; c++) pts[3 * i + c] = base[3 * i + c] + t[i] * dir[3 * i + c];
    return pts;
  };
  const fm = await field(along(new Float64Array(n)));
  const fe = [await field(along(exit[0])), await field(along(exit[1]))];
  const a = new Float64Array(n);
  const b = new Float64Array(n);
  const fa = new Float64Array(n);
  const fb = new Float64Array(n);
  const t = new Float64Array(n);
  const open: number[] = [];
  for (let i = 0; i < n; i++) {
    const sides = [0, 1].filter((k) => fm[i] < 0 !== fe[k][i] < 0);
    if (sides.length === 0) continue;
    const k = sides.length === 2 && Math.abs(exit[1][i]) < Math.abs(exit[0][i]) ? 1 : sides[0];
    [a[i], fa[i], b[i], fb[i]] = [0, fm[i], exit[k][i], fe[k][i]];
    open.push(i);
  }
  for (let round = 0; round < LINE_ROUNDS && open.length > 0; round++) {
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
