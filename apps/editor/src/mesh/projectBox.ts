import { cameraBasis, type CameraState } from '@sdfgraph/renderer';
import type { Box } from '@sdfgraph/mesh';

type Vec3 = [number, number, number];

/** A line on the image, in pixels from its top-left corner. */
export interface Segment {
  x1: number;
  y1: number;
  x2: number;
  y2: number;
}

/** Corner i of a box: bit 0 picks x, bit 1 y, bit 2 z (min or max). */
function corner(b: Box, i: number): Vec3 {
  return [i & 1 ? b.max[0] : b.min[0], i & 2 ? b.max[1] : b.min[1], i & 4 ? b.max[2] : b.min[2]];
}

/** The 12 edges of a box as pairs of corner indices: corners that differ in one bit. */
const EDGES: [number, number][] = [];
for (let i = 0; i < 8; i++) for (const bit of [1, 2, 4]) if (!(i & bit)) EDGES.push([i, i | bit]);

// Points closer than this in front of the eye are clipped: an edge through the camera would project to infinity.
const NEAR = 1e-3;

/**
 * The box's edges as the viewport's camera sees them, on an image of width x height pixels: the
 * inverse of cameraRay (the template's pinhole: u = (2x - 1) aspect tan(fov/2), v = (1 - 2y) tan(fov/2)).
 * Edges behind the eye are left out; edges that cross the near plane are cut there.
 */
export function projectBox(box: Box, camera: CameraState, width: number, height: number): Segment[] {
  const { fw, right, up } = cameraBasis(camera);
  const tanHalf = Math.tan((camera.fov * Math.PI) / 360);
  const aspect = width / height;
  const view = (p: Vec3): Vec3 => {
    const d: Vec3 = [p[0] - camera.eye[0], p[1] - camera.eye[1], p[2] - camera.eye[2]];
    const dot = (a: Vec3) => d[0] * a[0] + d[1] * a[1] + d[2] * a[2];
    return [dot(right), dot(up), dot(fw)];
  };
  const toImage = (v: Vec3) => ({
    x: ((v[0] / v[2] / (aspect * tanHalf) + 1) / 2) * width,
    y: ((1 - v[1] / v[2] / tanHalf) / 2) * height,
  });
  const out: Segment[] = [];
  for (const [i, j] of EDGES) {
    let a = view(corner(box, i));
    let b = view(corner(box, j));
    if (a[2] < NEAR && b[2] < NEAR) continue;
    // Cut the edge where it crosses the near plane, keeping the part in front.
    const cut = (p: Vec3, q: Vec3): Vec3 => {
      const t = (NEAR - p[2]) / (q[2] - p[2]);
      return [p[0] + (q[0] - p[0]) * t, p[1] + (q[1] - p[1]) * t, NEAR];
    };
    if (a[2] < NEAR) a = cut(a, b);
    else if (b[2] < NEAR) b = cut(b, a);
    const p = toImage(a);
    const q = toImage(b);
    out.push({ x1: p.x, y1: p.y, x2: q.x, y2: q.y });
  }
  return out;
}
