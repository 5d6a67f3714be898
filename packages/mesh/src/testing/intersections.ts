import type { MeshData } from '../types.js';

type V = [number, number, number];
const sub = (a: V, b: V): V => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const cross = (a: V, b: V): V => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const dot = (a: V, b: V) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

/** Whether segment p-q passes through the inside of triangle abc (Moller & Trumbore 1997, "Fast, minimum storage ray-triangle intersection"). */
function segmentHits(p: V, q: V, a: V, b: V, c: V): boolean {
  const d = sub(q, p);
  const e1 = sub(b, a);
  const e2 = sub(c, a);
  const h = cross(d, e2);
  const det = dot(e1, h);
  if (Math.abs(det) < 1e-18) return false;
  const s = sub(p, a);
  const u = dot(s, h) / det;
  if (u <= 1e-9 || u >= 1 - 1e-9) return false;
  const r = cross(s, e1);
  const v = dot(d, r) / det;
  if (v <= 1e-9 || u + v >= 1 - 1e-9) return false;
  const t = dot(e2, r) / det;
  return t > 1e-9 && t < 1 - 1e-9;
}

/** Pairs of triangles sharing no vertex where an edge of one passes through the other (a spatial hash of side `cell`). */
export function crossingPairs(mesh: MeshData, cell: number): number {
  const P = mesh.positions;
  const I = mesh.indices;
  const at = (i: number): V => [P[3 * i], P[3 * i + 1], P[3 * i + 2]];
  const buckets = new Map<string, number[]>();
  for (let t = 0; t < I.length / 3; t++) {
    const c = [0, 1, 2].map((k) => at(I[3 * t + k]));
    const lo = [0, 1, 2].map((a) => Math.floor(Math.min(c[0][a], c[1][a], c[2][a]) / cell));
    const hi = [0, 1, 2].map((a) => Math.floor(Math.max(c[0][a], c[1][a], c[2][a]) / cell));
    for (let x = lo[0]; x <= hi[0]; x++)
      for (let y = lo[1]; y <= hi[1]; y++)
        for (let z = lo[2]; z <= hi[2]; z++) {
          const k = `${x},${y},${z}`;
          const list = buckets.get(k);
          if (list) list.push(t);
          else buckets.set(k, [t]);
        }
  }
  const seen = new Set<number>();
  let pairs = 0;
  const T = I.length / 3;
  for (const list of buckets.values())
    for (let i = 0; i < list.length; i++)
      for (let j = i + 1; j < list.length; j++) {
        const [A, B] = [list[i], list[j]];
        if (seen.has(A * T + B)) continue;
        seen.add(A * T + B);
        const ia = [I[3 * A], I[3 * A + 1], I[3 * A + 2]];
        const ib = [I[3 * B], I[3 * B + 1], I[3 * B + 2]];
        if (ia.some((v) => ib.includes(v))) continue;
        const a = ia.map(at);
        const b = ib.map(at);
        let hit = false;
        for (let k = 0; k < 3 && !hit; k++)
          hit =
            segmentHits(a[k], a[(k + 1) % 3], b[0], b[1], b[2]) || segmentHits(b[k], b[(k + 1) % 3], a[0], a[1], a[2]);
        if (hit) pairs++;
      }
  return pairs;
}
