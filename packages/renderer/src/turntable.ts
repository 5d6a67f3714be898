import type { GroundPlane } from '@sdfgraph/compiler';
import type { Vec3 } from '@sdfgraph/graph';
import type { CameraState } from './camera.js';

/**
 * Turntable camera maths: the eye orbits the target with yaw about the world's Y axis and pitch
 * (elevation) clamped short of the poles, and the up vector is always world up, so the horizon never
 * rolls (the orbit of Blender's and most modelling tools' "turntable" mode). With a ground plane the
 * eye stays a margin above it. Pure functions of the view, so they can be tested without a page.
 */

/** World up: the turntable's yaw axis and the up vector of every view it makes. */
export const WORLD_UP: Readonly<Vec3> = Object.freeze([0, 1, 0]) as Readonly<Vec3>;

/** Highest elevation above (or below) the target's horizon, in radians: 88 degrees, short of the pole where yaw degenerates. */
export const MAX_PITCH = (88 * Math.PI) / 180;

/** Nearest the eye may come to the target (a dolly stops there instead of passing through it). */
const MIN_DISTANCE = 1e-3;

const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const add = (a: Vec3, b: Vec3): Vec3 => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const scale = (a: Vec3, s: number): Vec3 => [a[0] * s, a[1] * s, a[2] * s];
const dot = (a: Vec3, b: Vec3): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const length = (a: Vec3): number => Math.hypot(a[0], a[1], a[2]);
const clamp = (x: number, lo: number, hi: number): number => Math.min(hi, Math.max(lo, x));

/**
 * How far above the ground the eye stays, for an eye `distance` from its target: 2 % of it (so the
 * margin scales with the scene, as the view does), at least 0.001.
 */
export function groundMargin(distance: number): number {
  return Math.max(1e-3, 0.02 * distance);
}

/** Height of `p` above the plane, along its normal (negative below it). */
export function heightAbove(p: Vec3, ground: GroundPlane): number {
  return dot(p, ground.normal) - ground.offset;
}

/** The eye's yaw (about Y, 0 looking along -Z), pitch (elevation) and distance from the target. */
export function sphericalOf(c: CameraState): { yaw: number; pitch: number; distance: number } {
  const o = sub(c.eye, c.target);
  const distance = Math.max(length(o), MIN_DISTANCE);
  return { yaw: Math.atan2(o[0], o[2]), pitch: Math.asin(clamp(o[1] / distance, -1, 1)), distance };
}

/** The view from the target, yaw, pitch and distance: up is world up. */
function fromSpherical(c: CameraState, yaw: number, pitch: number, distance: number): CameraState {
  const flat = Math.cos(pitch) * distance;
  const eye: Vec3 = [
    c.target[0] + Math.sin(yaw) * flat,
    c.target[1] + Math.sin(pitch) * distance,
    c.target[2] + Math.cos(yaw) * flat,
  ];
  return { ...c, eye, up: [...WORLD_UP] as Vec3 };
}

/**
 * The lowest pitch at which an eye `distance` from `target` is the margin above a level ground
 * (normal +Y), or -MAX_PITCH when there is no such ground: from eye.y = target.y + distance sin(pitch).
 */
function lowestPitch(target: Vec3, distance: number, ground: GroundPlane | null): number {
  if (!ground || ground.normal[1] < 0.999) return -MAX_PITCH;
  const level = ground.offset / ground.normal[1] + groundMargin(distance);
  return Math.asin(clamp((level - target[1]) / distance, -1, 1));
}

/**
 * Lifts the eye to the margin above the ground along the plane's normal, where it is lower (a
 * ground that is not level, or a target so far under it that no pitch clears it).
 */
export function keepAboveGround(c: CameraState, ground: GroundPlane | null): CameraState {
  if (!ground) return c;
  let eye = c.eye;
  // Lifting changes the distance, and so the margin (by at most 2 % of the lift): a few rounds settle it.
  for (let i = 0; i < 8; i++) {
    const lift = groundMargin(length(sub(eye, c.target))) - heightAbove(eye, ground);
    if (lift <= 0) break;
    eye = add(eye, scale(ground.normal, lift * (1 + 1e-9) + 1e-12));
  }
  return eye === c.eye ? c : { ...c, eye };
}

/**
 * Orbits the eye around the target by `dYaw` (about world Y) and `dPitch` (up, in radians), with the
 * pitch clamped to +-MAX_PITCH and, over a level ground, to where the eye stays above it. Up becomes
 * world up.
 */
export function orbitTurntable(
  c: CameraState,
  dYaw: number,
  dPitch: number,
  ground: GroundPlane | null = null,
): CameraState {
  const s = sphericalOf(c);
  const low = Math.min(MAX_PITCH, Math.max(-MAX_PITCH, lowestPitch(c.target, s.distance, ground)));
  // A view already under the lowest pitch (a saved one, or the ground moved) rises to it, never further down.
  const pitch = clamp(s.pitch + dPitch, low, MAX_PITCH);
  return keepAboveGround(fromSpherical(c, s.yaw + dYaw, pitch, s.distance), ground);
}

/** Moves the eye along its line to the target: its distance times `factor` (under 1: closer). */
export function dollyTurntable(c: CameraState, factor: number, ground: GroundPlane | null = null): CameraState {
  const o = sub(c.eye, c.target);
  const d = length(o) || 1;
  const next = Math.max(MIN_DISTANCE, d * (Number.isFinite(factor) && factor > 0 ? factor : 1));
  return keepAboveGround({ ...c, eye: add(c.target, scale(o, next / d)), up: [...WORLD_UP] as Vec3 }, ground);
}

/**
 * Slides eye and target together across the view: `dx`, `dy` in pixels of a view `height` pixels
 * tall, so that the point at the target's depth follows the pointer.
 */
export function panTurntable(
  c: CameraState,
  dx: number,
  dy: number,
  height: number,
  ground: GroundPlane | null = null,
): CameraState {
  const o = sub(c.target, c.eye);
  const d = length(o) || 1;
  const fw = scale(o, 1 / d);
  // right = fw x up, up' = right x fw (the template's basis, camera.ts cameraBasis), with up = world up.
  const rightRaw: Vec3 = [-fw[2], 0, fw[0]];
  const rl = length(rightRaw);
  const right: Vec3 = rl > 1e-9 ? scale(rightRaw, 1 / rl) : [1, 0, 0];
  const upv: Vec3 = [
    right[1] * fw[2] - right[2] * fw[1],
    right[2] * fw[0] - right[0] * fw[2],
    right[0] * fw[1] - right[1] * fw[0],
  ];
  // One pixel at the target's depth spans 2 d tan(fov / 2) / height.
  const perPixel = (2 * d * Math.tan((c.fov * Math.PI) / 360)) / Math.max(1, height);
  const move = add(scale(right, -dx * perPixel), scale(upv, dy * perPixel));
  return keepAboveGround(
    { ...c, eye: add(c.eye, move), target: add(c.target, move), up: [...WORLD_UP] as Vec3 },
    ground,
  );
}
