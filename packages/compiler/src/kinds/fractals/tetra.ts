import type { Vec3 } from '@sdfgraph/graph';

/**
 * The plane-distance bound of the regular tetrahedron with vertices (1,1,1), (1,-1,-1), (-1,1,-1), (-1,-1,1),
 * exact inside and below the true distance outside; shared by the Sierpinski and KIFS kinds.
 */
export function tetraPlanes(z: Vec3): number {
  const t = Math.max(
    Math.max(z[0] + z[1] - z[2], z[0] - z[1] + z[2]),
    Math.max(-z[0] + z[1] + z[2], -z[0] - z[1] - z[2]),
  );
  return (t - 1) / Math.sqrt(3);
}

/** The three Sierpinski folds (reflections in the tetrahedron's symmetry planes through (1,1,1)), in place. */
export function foldTetra(z: Vec3): void {
  let t: number;
  if (z[0] + z[1] < 0) {
    t = z[0];
    z[0] = -z[1];
    z[1] = -t;
  }
  if (z[0] + z[2] < 0) {
    t = z[0];
    z[0] = -z[2];
    z[2] = -t;
  }
  if (z[1] + z[2] < 0) {
    t = z[2];
    z[2] = -z[1];
    z[1] = -t;
  }
}
