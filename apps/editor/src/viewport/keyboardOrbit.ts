import type { Vec3 } from '@sdfgraph/graph';
import { dollyTurntable, orbitTurntable, type ControlsKind, type GroundPlane } from '@sdfgraph/renderer';

interface View {
  eye: Vec3;
  target: Vec3;
  up: Vec3;
  fov: number;
}

const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const add = (a: Vec3, b: Vec3): Vec3 => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const scale = (a: Vec3, s: number): Vec3 => [a[0] * s, a[1] * s, a[2] * s];
const dot = (a: Vec3, b: Vec3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a: Vec3, b: Vec3): Vec3 => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];
const norm = (a: Vec3): Vec3 => scale(a, 1 / (Math.hypot(a[0], a[1], a[2]) || 1));

/** Rotates `v` about the unit axis `k` by `angle` radians (Rodrigues' rotation formula). */
function rotate(v: Vec3, k: Vec3, angle: number): Vec3 {
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  return add(add(scale(v, c), scale(cross(k, v), s)), scale(k, dot(k, v) * (1 - c)));
}

const STEP = (5 * Math.PI) / 180;

/**
 * The keyboard path for the viewport camera: arrows orbit around the target (5 degrees a press),
 * + and - move closer and further. With the turntable (the default) the orbit keeps world up and
 * the eye above `ground`, as the pointer does; otherwise it turns about the view's own axes.
 * Returns the new view, or null for keys it does not handle.
 */
export function orbitByKey(
  view: View,
  key: string,
  controls: ControlsKind | 'none' = 'trackball',
  ground: GroundPlane | null = null,
): View | null {
  if (controls === 'turntable') return turntableByKey(view, key, ground);
  const offset = sub(view.eye, view.target);
  const up = norm(view.up);
  const right = norm(cross(norm(scale(offset, -1)), up));
  let next: Vec3;
  switch (key) {
    case 'ArrowLeft':
      next = rotate(offset, up, -STEP);
      break;
    case 'ArrowRight':
      next = rotate(offset, up, STEP);
      break;
    case 'ArrowUp':
      next = rotate(offset, right, -STEP);
      break;
    case 'ArrowDown':
      next = rotate(offset, right, STEP);
      break;
    case '+':
    case '=':
      next = scale(offset, 0.9);
      break;
    case '-':
    case '_':
      next = scale(offset, 1 / 0.9);
      break;
    default:
      return null;
  }
  // Never pass over the poles, where the up vector would flip.
  if (Math.abs(dot(norm(next), up)) > 0.995) return null;
  return { ...view, eye: add(view.target, next) };
}

/** The turntable's keys: left and right yaw about world Y, up and down pitch, + and - dolly. */
function turntableByKey(view: View, key: string, ground: GroundPlane | null): View | null {
  switch (key) {
    case 'ArrowLeft':
      return orbitTurntable(view, -STEP, 0, ground);
    case 'ArrowRight':
      return orbitTurntable(view, STEP, 0, ground);
    case 'ArrowUp':
      return orbitTurntable(view, 0, STEP, ground);
    case 'ArrowDown':
      return orbitTurntable(view, 0, -STEP, ground);
    case '+':
    case '=':
      return dollyTurntable(view, 0.9, ground);
    case '-':
    case '_':
      return dollyTurntable(view, 1 / 0.9, ground);
    default:
      return null;
  }
}
