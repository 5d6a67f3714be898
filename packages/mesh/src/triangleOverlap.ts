/**
 * Whether triangles (a0, a1, a2) and (b0, b1, b2), given as offsets of their corners in `p` (xyz
 * per vertex), pass through each other: Moller 1997, "A fast triangle-triangle intersection test"
 * (each triangle against the other's plane, then the two intervals on the planes' common line).
 * Touching in a point or along a line of no width (a shared corner position, a vertex on the other
 * triangle's plane) does not count, within `eps` (a length); coplanar triangles count as apart,
 * since on a dual-contoured surface they are neighbours on one flat face.
 */
export function trianglesCross(
  p: ArrayLike<number>,
  a0: number,
  a1: number,
  a2: number,
  b0: number,
  b1: number,
  b2: number,
  eps: number,
): boolean {
  const nb = normal(p, b0, b1, b2);
  const lb = Math.hypot(nb[0], nb[1], nb[2]);
  if (!(lb > 0)) return false;
  const da = [0, 0, 0];
  if (!sides(p, [a0, a1, a2], nb, lb, b0, eps, da)) return false;
  const na = normal(p, a0, a1, a2);
  const la = Math.hypot(na[0], na[1], na[2]);
  if (!(la > 0)) return false;
  const db = [0, 0, 0];
  if (!sides(p, [b0, b1, b2], na, la, a0, eps, db)) return false;
  // The common line's direction; its largest component picks the axis to project on (Moller, section 3).
  const dx = Math.abs(na[1] * nb[2] - na[2] * nb[1]);
  const dy = Math.abs(na[2] * nb[0] - na[0] * nb[2]);
  const dz = Math.abs(na[0] * nb[1] - na[1] * nb[0]);
  if (!(Math.max(dx, dy, dz) > 1e-12 * la * lb)) return false;
  const axis = dx >= dy && dx >= dz ? 0 : dy >= dz ? 1 : 2;
  const ia = interval([p[a0 + axis], p[a1 + axis], p[a2 + axis]], da);
  const ib = interval([p[b0 + axis], p[b1 + axis], p[b2 + axis]], db);
  if (!ia || !ib) return false;
  return Math.min(ia[1], ib[1]) - Math.max(ia[0], ib[0]) > eps;
}

function normal(p: ArrayLike<number>, a: number, b: number, c: number): [number, number, number] {
  const ux = p[b] - p[a];
  const uy = p[b + 1] - p[a + 1];
  const uz = p[b + 2] - p[a + 2];
  const vx = p[c] - p[a];
  const vy = p[c + 1] - p[a + 1];
  const vz = p[c + 2] - p[a + 2];
  return [uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx];
}

/**
 * Signed distances of the corners from the plane (normal `n` of length `len` through offset `o`)
 * into `out`, those within eps set to 0; whether corners lie on both sides.
 */
function sides(
  p: ArrayLike<number>,
  corners: number[],
  n: number[],
  len: number,
  o: number,
  eps: number,
  out: number[],
): boolean {
  let pos = 0;
  let neg = 0;
  for (let i = 0; i < 3; i++) {
    const c = corners[i];
    let d = (n[0] * (p[c] - p[o]) + n[1] * (p[c + 1] - p[o + 1]) + n[2] * (p[c + 2] - p[o + 2])) / len;
    if (Math.abs(d) <= eps) d = 0;
    out[i] = d;
    if (d > 0) pos++;
    else if (d < 0) neg++;
  }
  // Corners on the plane with the rest on one side only touch it.
  return pos > 0 && neg > 0;
}

/** The stretch of the common line inside a triangle: projections `q`, plane distances `d` (Moller's compute_intervals). */
function interval(q: number[], d: number[]): [number, number] | null {
  // The corner alone on its side of the other plane.
  let k: number;
  if (d[0] * d[1] > 0) k = 2;
  else if (d[0] * d[2] > 0) k = 1;
  else if (d[1] * d[2] > 0 || d[0] !== 0) k = 0;
  else if (d[1] !== 0) k = 1;
  else if (d[2] !== 0) k = 2;
  else return null;
  const i = (k + 1) % 3;
  const j = (k + 2) % 3;
  const s = q[k] + ((q[i] - q[k]) * d[k]) / (d[k] - d[i]);
  const t = q[k] + ((q[j] - q[k]) * d[k]) / (d[k] - d[j]);
  return s < t ? [s, t] : [t, s];
}
