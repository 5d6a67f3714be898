import { cameraBasis, type CameraState } from '@sdfgraph/renderer';
import type { Light, Vec3 } from '@sdfgraph/graph';

/**
 * Where a point light sits on the viewport and where a drag puts it: the pinhole projection of the
 * ray marcher (main.glsl's sg_sample: rd = fw + tan(fov / 2) (uv.x right + uv.y up), uv = (2 px -
 * size) / height) and its inverse at the light's depth, so a dragged light stays under the pointer.
 */

/** A point on the viewport in CSS pixels from its top left, and the point's depth along the view. */
export interface ScreenPoint {
  x: number;
  y: number;
  depth: number;
}

const dot = (a: Vec3, b: Vec3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

/** `world` on a viewport of width x height CSS pixels; null behind the camera. */
export function projectPoint(camera: CameraState, world: Vec3, width: number, height: number): ScreenPoint | null {
  const { fw, right, up } = cameraBasis(camera);
  const v: Vec3 = [world[0] - camera.eye[0], world[1] - camera.eye[1], world[2] - camera.eye[2]];
  const depth = dot(v, fw);
  if (depth <= 1e-6) return null;
  const tanHalf = Math.tan((camera.fov * Math.PI) / 360);
  const u = dot(v, right) / depth / tanHalf;
  const w = dot(v, up) / depth / tanHalf;
  return { x: (u * height + width) / 2, y: height - (w * height + height) / 2, depth };
}

/** The world point under viewport point (x, y) at `depth` along the view: projectPoint's inverse. */
export function unprojectPoint(
  camera: CameraState,
  x: number,
  y: number,
  depth: number,
  width: number,
  height: number,
): Vec3 {
  const { fw, right, up } = cameraBasis(camera);
  const tanHalf = Math.tan((camera.fov * Math.PI) / 360);
  const u = (2 * x - width) / height;
  const w = (2 * (height - y) - height) / height;
  return [0, 1, 2].map((i) => camera.eye[i] + depth * (fw[i] + tanHalf * (u * right[i] + w * up[i]))) as Vec3;
}

/** `lights` with light `index` (a point light) moved to `position`. */
export function movePointLight(lights: readonly Light[], index: number, position: Vec3): Light[] {
  return lights.map((l, i) => (i === index && l.type === 'point' ? { ...l, position } : l));
}
