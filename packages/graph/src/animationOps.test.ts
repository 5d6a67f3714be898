import { describe, expect, it } from 'vitest';
import type { Animation } from './animation.js';
import {
  dropNodeTracks,
  findTrack,
  moveKey,
  removeKey,
  setDuration,
  setKey,
  setKeyEase,
  setLoop,
} from './animationOps.js';

const radius = { node: 'ball', param: 'radius' };
const ok = (r: { ok: boolean; animation?: Animation; reason?: string }): Animation => {
  if (!r.ok) throw new Error(r.reason);
  return r.animation!;
};

describe('animation edits', () => {
  it('setKey starts an animation, then adds keys in time order and replaces one at the same time', () => {
    let a = ok(setKey(undefined, radius, 2, 1.5));
    expect(a).toEqual({ duration: 4, tracks: [{ target: radius, keys: [{ t: 2, value: 1.5 }] }] });
    a = ok(setKey(a, radius, 1, 1, 'smooth'));
    a = ok(setKey(a, radius, 2, 2.5));
    expect(a.tracks[0].keys).toEqual([
      { t: 1, value: 1, ease: 'smooth' },
      { t: 2, value: 2.5 },
    ]);
    a = ok(setKey(a, { camera: 'eye' }, 0, [1, 2, 3]));
    expect(findTrack(a, { camera: 'eye' })).toBe(1);
    expect(setKey(a, radius, 5, 1)).toEqual({
      ok: false,
      reason: 'A key must lie within the animation (0 to 4 s); 5 s does not.',
    });
    // A first key later than the default length makes the animation long enough to hold it.
    expect(ok(setKey(undefined, radius, 6.5, 1)).duration).toBe(7);
  });

  it('setKey with round starts a rounding track, which later key edits keep', () => {
    const iterations = { node: 'm', param: 'iterations' };
    let a = ok(setKey(undefined, iterations, 0, 2, undefined, true));
    a = ok(setKey(a, iterations, 4, 6));
    expect(a.tracks).toEqual([
      {
        target: iterations,
        keys: [
          { t: 0, value: 2 },
          { t: 4, value: 6 },
        ],
        round: true,
      },
    ]);
    expect(ok(moveKey(a, 0, 1, 3)).tracks[0].round).toBe(true);
    expect(setKeyEase(a, 0, 0, 'smooth').tracks[0].round).toBe(true);
  });

  it('moveKey keeps the order, clamps to the duration and refuses a taken time', () => {
    let a = ok(setKey(undefined, radius, 1, 1));
    a = ok(setKey(a, radius, 2, 2));
    const moved = moveKey(a, 0, 0, 3);
    expect(moved.ok && moved.animation.tracks[0].keys).toEqual([
      { t: 2, value: 2 },
      { t: 3, value: 1 },
    ]);
    expect(moved.key).toBe(1);
    expect(ok(moveKey(a, 0, 1, 99)).tracks[0].keys[1].t).toBe(4);
    expect(moveKey(a, 0, 0, 2)).toEqual({ ok: false, reason: 'The track has a key at 2 s already.' });
  });

  it('removeKey drops the key, and the track with its last key', () => {
    let a = ok(setKey(undefined, radius, 1, 1));
    a = ok(setKey(a, radius, 2, 2));
    a = removeKey(a, 0, 0);
    expect(a.tracks[0].keys).toEqual([{ t: 2, value: 2 }]);
    expect(removeKey(a, 0, 0).tracks).toEqual([]);
  });

  it('setKeyEase changes one key', () => {
    const a = setKeyEase(ok(setKey(undefined, radius, 1, 1)), 0, 0, 'smooth');
    expect(a.tracks[0].keys[0]).toEqual({ t: 1, value: 1, ease: 'smooth' });
  });

  it('setDuration refuses to cut off keys and shortens the loop', () => {
    let a = ok(setLoop(ok(setKey(undefined, radius, 3, 1)), [1, 4]));
    expect(setDuration(a, 2)).toEqual({ ok: false, reason: 'A key lies at 3 s, past 2 s: move or delete it first.' });
    a = ok(setDuration(a, 3.5));
    expect([a.duration, a.loop]).toEqual([3.5, [1, 3.5]]);
    expect(setDuration(a, 0).ok).toBe(false);
  });

  it('setLoop checks the range and stores the whole animation as no loop', () => {
    const a = ok(setKey(undefined, radius, 1, 1));
    expect(ok(setLoop(a, [0.5, 2])).loop).toEqual([0.5, 2]);
    expect(ok(setLoop(a, [0, 4])).loop).toBeUndefined();
    expect(setLoop(a, [3, 2])).toEqual({
      ok: false,
      reason: 'The loop must start before it ends, both from 0 to 4 s (got 3 to 2 s).',
    });
  });

  it('dropNodeTracks forgets deleted nodes', () => {
    const a = ok(setKey(ok(setKey(undefined, radius, 1, 1)), { camera: 'fov' }, 1, 40));
    expect(dropNodeTracks(a, new Set(['ball'])).tracks.map((t) => t.target)).toEqual([{ camera: 'fov' }]);
    expect(dropNodeTracks(a, new Set(['other']))).toBe(a);
  });
});
