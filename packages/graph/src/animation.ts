import { z } from 'zod';
import { LIMITS } from './limits.js';
import type { CameraSettings, GraphNode, SceneDocument, Vec3 } from './types.js';

/**
 * Keyframed animation (format version 2, `animation` block): tracks of keys on float, vec3 and colour
 * params and on the camera's eye, target and fov. Everything here is pure and framework-free: the
 * editor samples it each frame into uniforms, the CLI and video export once per rendered time.
 */

/** How a key's value moves towards the next key: straight, or easing out of this key and into the next. */
export type AnimationEase = 'linear' | 'smooth';

/** An animated value: a number (float param, camera fov) or three numbers (vec3, colour, camera eye/target). */
export type AnimationValue = number | Vec3;

/** One key: the value at time `t` (seconds). `ease` (absent = linear) shapes the segment to the next key. */
export interface AnimationKey {
  t: number;
  value: AnimationValue;
  ease?: AnimationEase;
}

/** The camera values a track can animate. */
export type CameraChannel = 'eye' | 'target' | 'fov';

/** What a track animates: one param of one node, or one camera value. */
export type AnimationTarget = { node: string; param: string } | { camera: CameraChannel };

/** The keys of one target, in increasing time. */
export interface AnimationTrack {
  target: AnimationTarget;
  keys: AnimationKey[];
  /**
   * Sampled values are rounded to whole numbers (required on a track of an int param, so that every frame's
   * value is valid for it; optional on others). Stored in the track, so sampling needs no catalog.
   */
  round?: boolean;
}

/** The `animation` block: length in seconds, the range playback repeats, the tracks. */
export interface Animation {
  duration: number;
  /** `[start, end]` within `[0, duration]`; absent = the whole animation loops. */
  loop?: [number, number];
  tracks: AnimationTrack[];
}

/** Sizes the schema enforces, so a hostile file cannot make sampling or validation slow. */
export const ANIMATION_LIMITS = {
  /** Longest animation, in seconds (one hour). */
  duration: 3600,
  tracks: 1000,
  /** Keys of all tracks together. */
  keys: 20000,
} as const;

/** The most lists and objects an `animation` block adds to a document (for the parser's container limit). */
export const ANIMATION_MAX_CONTAINERS = 2 + 3 * ANIMATION_LIMITS.tracks + 2 * ANIMATION_LIMITS.keys;

export const CAMERA_CHANNELS: readonly CameraChannel[] = ['eye', 'target', 'fov'];

const finite = z
  .number({ error: (iss) => (iss.input === undefined ? 'is missing' : 'must be a finite number') })
  .refine((n) => Number.isFinite(n) && Math.abs(n) <= LIMITS.maxAbsNumber, {
    message: `must be a finite number between -${LIMITS.maxAbsNumber} and ${LIMITS.maxAbsNumber}`,
  });
const vec3 = z.tuple([finite, finite, finite]);

const keySchema = z.strictObject({
  t: finite,
  value: z.union([finite, vec3], { error: 'must be a number or a list of three numbers [x, y, z]' }),
  ease: z.enum(['linear', 'smooth'], { error: 'must be "linear" or "smooth"' }).optional(),
});

const targetSchema = z.union(
  [
    z.strictObject({ node: z.string().min(1).max(LIMITS.idLength), param: z.string().min(1).max(LIMITS.idLength) }),
    z.strictObject({ camera: z.enum(CAMERA_CHANNELS as [CameraChannel, ...CameraChannel[]]) }),
  ],
  { error: 'must be { "node": "<node id>", "param": "<param name>" } or { "camera": "eye" | "target" | "fov" }' },
);

const trackSchema = z.strictObject({
  target: targetSchema,
  keys: z
    .array(keySchema)
    .min(1, 'must hold at least one key')
    .max(ANIMATION_LIMITS.keys, `may hold at most ${ANIMATION_LIMITS.keys} keys`),
  round: z.boolean({ error: 'must be true or false' }).optional(),
});

/**
 * The structural schema of the `animation` block (zod). Whether targets exist, keys are in order and
 * values fit their param is checked by `checkAnimation`, which knows the document and the catalog.
 */
export const animationSchema = z.strictObject({
  duration: finite.refine((d) => d > 0 && d <= ANIMATION_LIMITS.duration, {
    message: `must be more than 0 and at most ${ANIMATION_LIMITS.duration} seconds`,
  }),
  loop: z.tuple([finite, finite], { error: 'must be a list [start, end] of two times in seconds' }).optional(),
  tracks: z
    .array(trackSchema)
    .max(ANIMATION_LIMITS.tracks, `may hold at most ${ANIMATION_LIMITS.tracks} tracks`)
    .refine((tracks) => tracks.reduce((n, track) => n + track.keys.length, 0) <= ANIMATION_LIMITS.keys, {
      message: `may hold at most ${ANIMATION_LIMITS.keys} keys in all`,
    }),
});

/** The range playback repeats: the block's `loop`, or the whole animation. */
export function loopRange(animation: Animation): [number, number] {
  return animation.loop ?? [0, animation.duration];
}

/**
 * The time the animation shows at timeline time `t`: negative (or NaN) times show 0; up to the loop's
 * end, `t` itself (clamped to the duration); past the loop's end, `t` wraps into `[loop start, loop end)`,
 * so a part before the loop plays once and the loop then repeats.
 */
export function animationTime(animation: Animation, t: number): number {
  if (!(t > 0)) return 0;
  const [start, end] = loopRange(animation);
  if (t <= end || !(end > start)) return Math.min(t, animation.duration);
  return start + ((t - start) % (end - start));
}

/** The smooth ease: smoothstep, the cubic Hermite curve with zero slope at both ends (GLSL ES 3.00 spec, 8.3). */
export function smoothEase(u: number): number {
  return u * u * (3 - 2 * u);
}

/**
 * A track's value at time `t` (no loop wrapping here: see `animationTime`). Before the first key it holds
 * the first value, after the last key the last; between two keys it interpolates per component, with the
 * earlier key's ease. Keys must be in increasing time (as `checkAnimation` requires). A `round` track
 * rounds the value (each component) to the nearest whole number.
 *
 * @example
 * sampleTrack({ target: { camera: 'fov' }, keys: [{ t: 0, value: 30 }, { t: 2, value: 50 }] }, 0.5); // 35
 */
export function sampleTrack(track: AnimationTrack, t: number): AnimationValue {
  const value = interpolate(track.keys, t);
  if (!track.round) return value;
  return typeof value === 'number'
    ? Math.round(value)
    : [Math.round(value[0]), Math.round(value[1]), Math.round(value[2])];
}

function interpolate(keys: AnimationKey[], t: number): AnimationValue {
  const first = keys[0];
  if (!(t > first.t)) return first.value;
  const last = keys[keys.length - 1];
  if (t >= last.t) return last.value;
  // Binary search for the segment [keys[lo], keys[lo + 1]) holding t.
  let lo = 0;
  let hi = keys.length - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (keys[mid].t <= t) lo = mid;
    else hi = mid;
  }
  const a = keys[lo];
  const b = keys[hi];
  const linear = (t - a.t) / (b.t - a.t);
  const u = a.ease === 'smooth' ? smoothEase(linear) : linear;
  return mixValues(a.value, b.value, u);
}

/** `a + (b - a) * u`, per component; values of different shapes (refused by validation) step at the end. */
function mixValues(a: AnimationValue, b: AnimationValue, u: number): AnimationValue {
  if (typeof a === 'number' && typeof b === 'number') return a + (b - a) * u;
  if (Array.isArray(a) && Array.isArray(b))
    return [a[0] + (b[0] - a[0]) * u, a[1] + (b[1] - a[1]) * u, a[2] + (b[2] - a[2]) * u];
  return a;
}

/** The document with every track's value at timeline time `t` written into it; `wrap: false` skips the loop. */
export interface ApplyAnimationOptions {
  /** Wrap times past the loop's end into the loop (default true; the editor's scrubbing passes false). */
  wrap?: boolean;
}

/**
 * The document as it looks at timeline time `t` (seconds): each track's sampled value written into its
 * node param or camera value. Pure: the input is not changed, and nodes without tracks keep their objects.
 * A document without tracks comes back as the same object. Targets that do not exist are skipped
 * (`checkAnimation` reports them).
 *
 * @example
 * const frame = applyAnimation(doc, 1.5); // render `frame` with time animationTime(doc.animation, 1.5)
 */
export function applyAnimation(doc: SceneDocument, t: number, options: ApplyAnimationOptions = {}): SceneDocument {
  const animation = doc.animation;
  if (!animation || animation.tracks.length === 0) return doc;
  const time = options.wrap === false ? Math.min(Math.max(t, 0), animation.duration) || 0 : animationTime(animation, t);
  const params = new Map<string, Record<string, AnimationValue>>();
  let camera: CameraSettings | undefined = doc.camera;
  for (const track of animation.tracks) {
    const value = sampleTrack(track, time);
    const target = track.target;
    if ('camera' in target) {
      if (camera) camera = { ...camera, [target.camera]: value };
    } else {
      const set = params.get(target.node);
      if (set) set[target.param] = value;
      else params.set(target.node, { [target.param]: value });
    }
  }
  const nodes = params.size === 0 ? doc.nodes : doc.nodes.map((n) => withParams(n, params.get(n.id)));
  return { ...doc, nodes, ...(camera ? { camera } : {}) };
}

function withParams(node: GraphNode, values: Record<string, AnimationValue> | undefined): GraphNode {
  if (!values) return node;
  const params = { ...node.params };
  // Only params the node has: a track naming another is reported by checkAnimation, never added here.
  for (const [name, value] of Object.entries(values)) if (name in params) params[name] = value;
  return { ...node, params };
}

/** Whether two targets name the same param or camera value. */
export function sameTarget(a: AnimationTarget, b: AnimationTarget): boolean {
  if ('camera' in a) return 'camera' in b && a.camera === b.camera;
  return 'node' in b && a.node === b.node && a.param === b.param;
}

/**
 * What to render at timeline time `t`: the animated document and the time its Time nodes read (the
 * animation's time, loop applied, so Time nodes repeat with the loop; `t` itself without an animation).
 * The CLI's `--time`, the editor and video export all render through it.
 *
 * @example
 * const frame = animationFrame(doc, 2.5); // compile frame.doc; pack its uniforms at frame.time
 */
export function animationFrame(doc: SceneDocument, t: number): { doc: SceneDocument; time: number } {
  return { doc: applyAnimation(doc, t), time: doc.animation ? animationTime(doc.animation, t) : t };
}
