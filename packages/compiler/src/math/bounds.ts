import type { Vec3 } from '@sdfgraph/graph';
import { add, length, scale, sub } from './glslMath.js';

/** A bounding sphere in the node's own (input-point) frame; `null` means unbounded. */
export interface Sphere {
  center: Vec3;
  radius: number;
}
export type Bound = Sphere | null;

/** The smallest sphere enclosing two spheres; unbounded if either is. */
export function enclose(a: Bound, b: Bound): Bound {
  if (!a || !b) return null;
  const d = length(sub(b.center, a.center));
  if (d + b.radius <= a.radius) return a;
  if (d + a.radius <= b.radius) return b;
  const radius = (d + a.radius + b.radius) / 2;
  const center = d > 0 ? add(a.center, scale(sub(b.center, a.center), (radius - a.radius) / d)) : a.center;
  return { center, radius };
}

/**
 * Encloses many spheres in one nearly as small as the smallest: the better of the pairwise merge and
 * a centre refined by Badoiu-Clarkson iterations (step 1/(k+1) towards the farthest sphere; Badoiu &
 * Clarkson, "Optimal core-sets for balls", 2003) from the centre of the spheres' box, keeping the best
 * centre seen. Each candidate's radius is the farthest member surface from its centre, so whichever
 * is chosen encloses every sphere.
 */
export function encloseAll(bounds: readonly Bound[]): Bound {
  if (bounds.length === 0) return null;
  if (bounds.some((b) => !b)) return null;
  const spheres = bounds as readonly Sphere[];
  let best: Sphere = spheres[0];
  for (let i = 1; i < spheres.length; i++) best = enclose(best, spheres[i])!;
  if (spheres.length <= 2) return best;
  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  for (const { center, radius } of spheres) {
    for (let axis = 0; axis < 3; axis++) {
      lo[axis] = Math.min(lo[axis], center[axis] - radius);
      hi[axis] = Math.max(hi[axis], center[axis] + radius);
    }
  }
  let x = (lo[0] + hi[0]) / 2;
  let y = (lo[1] + hi[1]) / 2;
  let z = (lo[2] + hi[2]) / 2;
  for (let k = 1; k <= BADOIU_CLARKSON_STEPS + 1; k++) {
    // The sphere reaching farthest from (x, y, z), and how far.
    let far = spheres[0];
    let farD = 0;
    let reach = -Infinity;
    for (const s of spheres) {
      const dx = s.center[0] - x;
      const dy = s.center[1] - y;
      const dz = s.center[2] - z;
      const d = Math.sqrt(dx * dx + dy * dy + dz * dz);
      if (d + s.radius > reach) {
        far = s;
        farD = d;
        reach = d + s.radius;
      }
    }
    if (reach < best.radius) best = { center: [x, y, z], radius: reach };
    if (k > BADOIU_CLARKSON_STEPS) break;
    // Step 1 / (k + 1) of the way to that sphere's farthest point.
    const out = farD > 0 ? far.radius / farD : 0;
    const step = 1 / (k + 1);
    x += (far.center[0] + (far.center[0] - x) * out - x) * step;
    y += (far.center[1] + (far.center[1] - y) * out - y) * step;
    z += (far.center[2] + (far.center[2] - z) * out - z) * step;
  }
  return best;
}

/** Refinement steps of encloseAll: within a few percent of the minimal sphere for culling groups. */
const BADOIU_CLARKSON_STEPS = 64;

/** A box of half extents `half` about `center`, rounded by `radius`: the points within `radius` of it. */
export interface RoundedBox {
  center: Vec3;
  half: Vec3;
  radius: number;
}

/**
 * A rounded box enclosing spheres: rounding r = the smallest radius, and the box around every
 * sphere's centre grown by its radius less r. A sphere of radius s >= r lies in the cube of half
 * s - r about its centre rounded by r (its farthest point from that cube, along an axis, is r away).
 * One sphere gives itself; many of one size give their centres' box rounded by that size.
 */
export function roundedBoxAround(spheres: readonly Sphere[]): RoundedBox {
  const radius = Math.max(0, Math.min(...spheres.map((s) => s.radius)));
  const lo: Vec3 = [Infinity, Infinity, Infinity];
  const hi: Vec3 = [-Infinity, -Infinity, -Infinity];
  for (const s of spheres) {
    for (let axis = 0; axis < 3; axis++) {
      lo[axis] = Math.min(lo[axis], s.center[axis] - (s.radius - radius));
      hi[axis] = Math.max(hi[axis], s.center[axis] + (s.radius - radius));
    }
  }
  return { center: scale(add(lo, hi), 0.5), half: scale(sub(hi, lo), 0.5), radius };
}

/** Grows a sphere by `r` (for rounding, shells, displacement, smooth blends). */
export function grow(b: Bound, r: number): Bound {
  return b ? { center: b.center, radius: b.radius + Math.abs(r) } : null;
}

/** The smaller of two bounds, for intersections (either encloses the result). */
export function smaller(a: Bound, b: Bound): Bound {
  if (!a) return b;
  if (!b) return a;
  return a.radius <= b.radius ? a : b;
}

/** Sphere centred at `center` with radius `radius`. */
export const sphereAt = (center: Vec3, radius: number): Sphere => ({ center, radius });

/**
 * A sphere enclosing the child wherever it is turned about the coordinate axis `axis` (0 = x, 1 = y,
 * 2 = z) through the origin: rotations about an axis keep the coordinate along it and the distance from it.
 */
export function aroundAxis(b: Bound, axis: 0 | 1 | 2): Bound {
  if (!b) return null;
  const center: Vec3 = [0, 0, 0];
  center[axis] = b.center[axis];
  return { center, radius: length(sub(b.center, center)) + b.radius };
}
