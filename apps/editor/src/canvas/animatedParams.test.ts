import { describe, expect, it } from 'vitest';
import type { Animation } from '@sdfgraph/graph';
import { animatedParams, hasNodeTracks } from './animatedParams';

/** The QA case: Translate "ta" keyed from offset [-1.4, 0.55, 0] at 0 s to [0.5, 0.55, 0] at 2 s. */
const animation: Animation = {
  duration: 4,
  tracks: [
    {
      target: { node: 'ta', param: 'offset' },
      keys: [
        { t: 0, value: [-1.4, 0.55, 0] },
        { t: 2, value: [0.5, 0.55, 0] },
      ],
    },
    { target: { node: 'ta', param: 'gone' }, keys: [{ t: 0, value: 1 }] },
    { target: { camera: 'fov' }, keys: [{ t: 0, value: 30 }] },
  ],
};
const stored = { offset: [-1.4, 0.55, 0] as [number, number, number], label: 'x' };

describe('animatedParams (the values a node card shows)', () => {
  it('shows a keyed param at the playhead, not its stored value', () => {
    const at1 = animatedParams(animation, 'ta', stored, 1);
    expect((at1.offset as number[]).map((v) => +v.toFixed(6))).toEqual([-0.45, 0.55, 0]);
    expect(at1.label).toBe('x');
    expect(animatedParams(animation, 'ta', stored, 3).offset).toEqual([0.5, 0.55, 0]);
  });

  it('never adds a param the node lacks, and leaves unkeyed nodes as they are', () => {
    expect(Object.keys(animatedParams(animation, 'ta', stored, 1))).toEqual(['offset', 'label']);
    expect(animatedParams(animation, 'other', stored, 1)).toBe(stored);
    expect(animatedParams(undefined, 'ta', stored, 1)).toBe(stored);
    expect([hasNodeTracks(animation, 'ta'), hasNodeTracks(animation, 'other'), hasNodeTracks(undefined, 'ta')]).toEqual(
      [true, false, false],
    );
  });
});
