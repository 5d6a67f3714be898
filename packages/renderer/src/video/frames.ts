import { animationFrame, type SceneDocument } from '@sdfgraph/graph';
import { normalizeCamera, type CameraState } from '../camera.js';

/**
 * Which frames an animation export renders: `count` frames from `start` seconds at `fps`. Frame i
 * shows time start + i / fps whatever the machine's speed, so a video has every frame.
 */
export interface FrameRange {
  /** Timeline time of the first frame, in seconds. */
  start: number;
  /** Frames per second. */
  fps: number;
  /** How many frames. */
  count: number;
}

/** The most frames one export renders (an hour at 30 fps would be 108000: a mistake more than a wish). */
export const MAX_FRAMES = 36000;

/** Highest frame rate an export accepts. */
export const MAX_FPS = 240;

/** The timeline time of frame `i`. */
export function frameTime(range: FrameRange, i: number): number {
  return range.start + i / range.fps;
}

/**
 * The frames covering `[start, end)` seconds at `fps` (end exclusive, so 0..2 s at 24 fps is 48
 * frames lasting exactly 2 s), or a sentence saying what is wrong with the three numbers.
 */
export function framesBetween(start: number, end: number, fps: number): FrameRange | string {
  if (!Number.isFinite(start) || start < 0) return `Start must be a time of 0 seconds or more (got ${start}).`;
  if (!Number.isFinite(end) || end <= start) return `End must be after start (${start} s; got ${end}).`;
  if (!Number.isFinite(fps) || fps <= 0 || fps > MAX_FPS)
    return `Frames per second must be in 1..${MAX_FPS} (got ${fps}).`;
  // Rounded, not floored: 0.1 s steps in binary floating point land a hair under whole frames.
  const count = Math.max(1, Math.round((end - start) * fps));
  if (count > MAX_FRAMES) return `That is ${count} frames; an export renders at most ${MAX_FRAMES}.`;
  return { start, fps, count };
}

/** One frame's scene: the document with its keyframes applied, the Time node's value, the camera. */
export interface FrameScene {
  doc: SceneDocument;
  /** What the Time node reads: the animation's time (looped like the timeline), or `t` without an animation. */
  time: number;
  camera: CameraState;
}

/**
 * The scene at timeline time `t` (keyframes, sdfgraph format 2): animationFrame writes every track's
 * value and gives the Time nodes' time (as `sdfgraph render --time` does); the camera's animated
 * channels go over `camera` (the view being exported) and the rest of the view stays as it is.
 */
export function sceneAt(doc: SceneDocument, t: number, camera: CameraState): FrameScene {
  const animation = doc.animation;
  if (!animation || animation.tracks.length === 0) return { doc, time: t, camera };
  // The view as the document's camera, so that camera tracks land on it (applyAnimation sets only
  // the channels it has tracks for).
  const frame = animationFrame({ ...doc, camera: { ...camera } }, t);
  return { doc: frame.doc, time: frame.time, camera: normalizeCamera(frame.doc.camera, camera) };
}
