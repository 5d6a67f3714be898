import { createStore, type StoreApi } from 'zustand/vanilla';
import { DEFAULT_DURATION, loopRange, type Animation } from '@sdfgraph/graph';

/** A key of the timeline, by track and key index in the document's animation. */
export interface KeyRef {
  track: number;
  key: number;
}

/**
 * The timeline's playhead: the time shown, whether it plays, and the selected key. UI state, never in
 * the undo history or the file; the document holds the keys.
 */
export interface PlaybackState {
  /** Seconds, within the animation. */
  time: number;
  playing: boolean;
  /** The key the timeline has selected (for its ease, moving and deleting), or null. */
  selected: KeyRef | null;
  play(): void;
  pause(): void;
  /** Moves the playhead (a scrub): clamped to `[0, duration]`. */
  seek(t: number, animation: Animation | undefined): void;
  /** Advances a playing playhead by `dt` seconds, wrapping from the loop's end to its start. */
  advance(dt: number, animation: Animation | undefined): void;
  select(key: KeyRef | null): void;
}

export type Playback = StoreApi<PlaybackState>;

/** The animation's length, or the length a first key would start (the timeline shows it before any key). */
export const durationOf = (animation: Animation | undefined): number => animation?.duration ?? DEFAULT_DURATION;

/** The playhead time after `dt` seconds of play from `t`: past the loop's end it comes round to the loop's start. */
export function advanceTime(t: number, dt: number, animation: Animation | undefined): number {
  const [start, end] = animation ? loopRange(animation) : [0, DEFAULT_DURATION];
  const next = t + Math.max(0, dt);
  if (next < end || !(end > start)) return Math.min(next, durationOf(animation));
  return start + ((next - start) % (end - start));
}

export function createPlayback(): Playback {
  return createStore<PlaybackState>()((set) => ({
    time: 0,
    playing: false,
    selected: null,
    play: () => set({ playing: true }),
    pause: () => set({ playing: false }),
    seek: (t, animation) => set({ time: Math.min(Math.max(Number.isFinite(t) ? t : 0, 0), durationOf(animation)) }),
    advance: (dt, animation) => set((s) => ({ time: advanceTime(s.time, dt, animation) })),
    select: (selected) => set({ selected }),
  }));
}
