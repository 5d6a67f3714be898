import {
  ANIMATION_LIMITS,
  sameTarget,
  type Animation,
  type AnimationEase,
  type AnimationKey,
  type AnimationTarget,
  type AnimationValue,
} from './animation.js';

/**
 * Pure edits of an `animation` block, as the editor's timeline makes them. Each returns a new block
 * (never changing its input), or a sentence saying why the edit is refused.
 */
export type AnimationEdit = { ok: true; animation: Animation } | { ok: false; reason: string };

/** The length a scene's first key starts (seconds), unless the key lies later. */
export const DEFAULT_DURATION = 4;

/** Two key times closer than this are the same time (a key set again at the playhead replaces its value). */
const SAME_TIME = 1e-6;

const copyValue = (v: AnimationValue): AnimationValue => (typeof v === 'number' ? v : [v[0], v[1], v[2]]);

/** An empty animation of the default length. */
export function emptyAnimation(duration = DEFAULT_DURATION): Animation {
  return { duration, tracks: [] };
}

/**
 * Sets the value of `target` at time `t`: replaces the key at that time, or adds one (in time order),
 * starting the track (and the animation, when `animation` is undefined) if there is none.
 * A new key takes `ease` (default linear); a replaced key keeps its ease unless `ease` is given.
 * `round` marks a track it starts as rounding its values (an int param's track must).
 */
export function setKey(
  animation: Animation | undefined,
  target: AnimationTarget,
  t: number,
  value: AnimationValue,
  ease?: AnimationEase,
  round?: boolean,
): AnimationEdit {
  const base = animation ?? emptyAnimation(Math.max(DEFAULT_DURATION, Math.ceil(t)));
  if (!(t >= 0 && t <= base.duration))
    return { ok: false, reason: `A key must lie within the animation (0 to ${base.duration} s); ${t} s does not.` };
  const index = base.tracks.findIndex((tr) => sameTarget(tr.target, target));
  const keys = index >= 0 ? base.tracks[index].keys : [];
  const at = keys.findIndex((k) => Math.abs(k.t - t) < SAME_TIME);
  let next: AnimationKey[];
  if (at >= 0) {
    next = keys.slice();
    const kept = ease ?? keys[at].ease;
    next[at] = { t: keys[at].t, value: copyValue(value), ...(kept ? { ease: kept } : {}) };
  } else {
    if (countKeys(base) >= ANIMATION_LIMITS.keys)
      return { ok: false, reason: `An animation holds at most ${ANIMATION_LIMITS.keys} keys.` };
    const key: AnimationKey = { t, value: copyValue(value), ...(ease ? { ease } : {}) };
    next = [...keys, key].sort((a, b) => a.t - b.t);
  }
  if (index >= 0) return { ok: true, animation: withKeys(base, index, next) };
  if (base.tracks.length >= ANIMATION_LIMITS.tracks)
    return { ok: false, reason: `An animation holds at most ${ANIMATION_LIMITS.tracks} tracks.` };
  const track = { target: { ...target }, keys: next, ...(round ? { round } : {}) };
  return { ok: true, animation: { ...base, tracks: [...base.tracks, track] } };
}

/** Removes key `key` of track `track`; a track left without keys goes too. */
export function removeKey(animation: Animation, track: number, key: number): Animation {
  const keys = animation.tracks[track]?.keys;
  if (!keys || key < 0 || key >= keys.length) return animation;
  if (keys.length === 1) return { ...animation, tracks: animation.tracks.filter((_, i) => i !== track) };
  return withKeys(
    animation,
    track,
    keys.filter((_, i) => i !== key),
  );
}

/**
 * Moves a key to time `t` (clamped to the animation), keeping the keys in order; refused when another
 * key of the track is at that time already. Returns the key's new index with the block.
 */
export function moveKey(animation: Animation, track: number, key: number, t: number): AnimationEdit & { key?: number } {
  const keys = animation.tracks[track]?.keys;
  if (!keys?.[key]) return { ok: false, reason: 'That key no longer exists.' };
  const time = Math.min(Math.max(Number.isFinite(t) ? t : 0, 0), animation.duration);
  if (keys.some((k, i) => i !== key && Math.abs(k.t - time) < SAME_TIME))
    return { ok: false, reason: `The track has a key at ${round(time)} s already.` };
  const moved = { ...keys[key], t: time };
  const next = keys.map((k, i) => (i === key ? moved : k)).sort((a, b) => a.t - b.t);
  return { ok: true, animation: withKeys(animation, track, next), key: next.indexOf(moved) };
}

/** Sets how key `key` eases towards the next key. */
export function setKeyEase(animation: Animation, track: number, key: number, ease: AnimationEase): Animation {
  const keys = animation.tracks[track]?.keys;
  if (!keys?.[key]) return animation;
  return withKeys(
    animation,
    track,
    keys.map((k, i) => (i === key ? { ...k, ease } : k)),
  );
}

/** Changes the length; refused while a key lies past the new end. A loop is cut to fit. */
export function setDuration(animation: Animation | undefined, duration: number): AnimationEdit {
  if (!(duration > 0 && duration <= ANIMATION_LIMITS.duration))
    return { ok: false, reason: `The duration must be more than 0 and at most ${ANIMATION_LIMITS.duration} seconds.` };
  const base = animation ?? emptyAnimation(duration);
  const late = Math.max(0, ...base.tracks.flatMap((tr) => tr.keys.map((k) => k.t)));
  if (late > duration)
    return { ok: false, reason: `A key lies at ${round(late)} s, past ${round(duration)} s: move or delete it first.` };
  const next: Animation = { ...base, duration };
  if (base.loop) {
    const end = Math.min(base.loop[1], duration);
    const start = Math.min(base.loop[0], end);
    if (start < end) next.loop = [start, end];
    else delete next.loop;
  }
  return { ok: true, animation: next };
}

/** Sets the range playback repeats; `[0, duration]` is stored as no loop field (the whole animation). */
export function setLoop(animation: Animation | undefined, loop: [number, number]): AnimationEdit {
  const base = animation ?? emptyAnimation();
  const [start, end] = loop;
  if (!(start >= 0 && end <= base.duration && start < end))
    return {
      ok: false,
      reason: `The loop must start before it ends, both from 0 to ${base.duration} s (got ${round(start)} to ${round(end)} s).`,
    };
  const next: Animation = { ...base, loop: [start, end] };
  if (start === 0 && end === base.duration) delete next.loop;
  return { ok: true, animation: next };
}

/** The block without the tracks of nodes `ids` (they were deleted), or the same block when none had any. */
export function dropNodeTracks(animation: Animation, ids: ReadonlySet<string>): Animation {
  const tracks = animation.tracks.filter((tr) => !('node' in tr.target && ids.has(tr.target.node)));
  return tracks.length === animation.tracks.length ? animation : { ...animation, tracks };
}

/** Index of the track animating `target`, or -1. */
export function findTrack(animation: Animation | undefined, target: AnimationTarget): number {
  return animation ? animation.tracks.findIndex((tr) => sameTarget(tr.target, target)) : -1;
}

function withKeys(animation: Animation, track: number, keys: AnimationKey[]): Animation {
  return {
    ...animation,
    tracks: animation.tracks.map((tr, i) => (i === track ? { ...tr, keys } : tr)),
  };
}

const countKeys = (a: Animation) => a.tracks.reduce((n, tr) => n + tr.keys.length, 0);
const round = (t: number) => Math.round(t * 1000) / 1000;
