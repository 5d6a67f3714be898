import { TEMPLATE_UNIFORMS } from '@sdfgraph/compiler';
import type { SceneDocument, Vec3 } from '@sdfgraph/graph';

/** The view: where the eye is, what it looks at, which way is up, vertical field of view in degrees. */
export interface CameraState {
  eye: Vec3;
  target: Vec3;
  up: Vec3;
  fov: number;
}

function templateVec(name: string): number[] {
  const u = TEMPLATE_UNIFORMS.find((x) => x.name === name);
  if (!u) throw new Error(`missing template uniform ${name}`);
  return u.value;
}

/** The template's default view (shaders/raymarch/uniforms.glsl). */
export const DEFAULT_CAMERA: Readonly<CameraState> = Object.freeze({
  eye: templateVec('sg_eye') as Vec3,
  target: templateVec('sg_target') as Vec3,
  up: templateVec('sg_up') as Vec3,
  fov: templateVec('sg_fov')[0],
});

const finite3 = (v: unknown): v is Vec3 =>
  Array.isArray(v) && v.length === 3 && v.every((c) => typeof c === 'number' && Number.isFinite(c));

/** Merges a partial camera over `base`, ignoring malformed parts; fov is clamped to 1..179 degrees. */
export function normalizeCamera(
  c: Partial<CameraState> | undefined,
  base: Readonly<CameraState> = DEFAULT_CAMERA,
): CameraState {
  const eye = finite3(c?.eye) ? ([...c.eye] as Vec3) : ([...base.eye] as Vec3);
  let target = finite3(c?.target) ? ([...c.target] as Vec3) : ([...base.target] as Vec3);
  if (eye.every((v, i) => v === target[i])) target = [target[0], target[1], target[2] - 1];
  const up = finite3(c?.up) && c.up.some((v) => v !== 0) ? ([...c.up] as Vec3) : ([...base.up] as Vec3);
  const fov = typeof c?.fov === 'number' && Number.isFinite(c.fov) ? Math.min(179, Math.max(1, c.fov)) : base.fov;
  return { eye, target, up, fov };
}

/** The view a document opens with (its `camera` block over the defaults). */
export function cameraFromDocument(doc: Pick<SceneDocument, 'camera'> | undefined): CameraState {
  return normalizeCamera(doc?.camera as Partial<CameraState> | undefined);
}

/** Uniform values for a camera. */
export function cameraUniforms(c: CameraState): Record<string, number | number[]> {
  return { sg_eye: [...c.eye], sg_target: [...c.target], sg_up: [...c.up], sg_fov: c.fov };
}

/** The unit view basis (forward, right, up) the template builds from a camera. */
export function cameraBasis(c: CameraState): { fw: Vec3; right: Vec3; up: Vec3 } {
  const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
  const cross = (a: Vec3, b: Vec3): Vec3 => [
    a[1] * b[2] - a[2] * b[1],
    a[2] * b[0] - a[0] * b[2],
    a[0] * b[1] - a[1] * b[0],
  ];
  const norm = (a: Vec3): Vec3 => {
    const l = Math.hypot(a[0], a[1], a[2]) || 1;
    return [a[0] / l, a[1] / l, a[2] / l];
  };
  const fw = norm(sub(c.target, c.eye));
  const right = norm(cross(fw, c.up));
  return { fw, right, up: cross(right, fw) };
}

/**
 * The ray through a point of the image, as the template computes it: x, y in 0..1 from the
 * top-left corner, aspect = width / height.
 */
export function cameraRay(c: CameraState, x: number, y: number, aspect: number): { origin: Vec3; dir: Vec3 } {
  const { fw, right, up } = cameraBasis(c);
  const tanHalf = Math.tan((c.fov * Math.PI) / 360);
  const u = (2 * x - 1) * aspect * tanHalf;
  const v = (1 - 2 * y) * tanHalf;
  const d: Vec3 = [
    fw[0] + u * right[0] + v * up[0],
    fw[1] + u * right[1] + v * up[1],
    fw[2] + u * right[2] + v * up[2],
  ];
  const l = Math.hypot(d[0], d[1], d[2]);
  return { origin: [...c.eye] as Vec3, dir: [d[0] / l, d[1] / l, d[2] / l] };
}
