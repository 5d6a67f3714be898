import { describe, expect, it } from 'vitest';
import { predictFrameMs } from './timeLimit.js';

describe('predictFrameMs', () => {
  it('separates a fixed cost from the cost per area with two probes', () => {
    // 2 ms fixed + 800 ms for the whole frame: at 1/8 scale 2 + 800/64 = 14.5 ms, at 1/4 2 + 50 = 52 ms.
    expect(
      predictFrameMs([
        { scale: 1 / 8, ms: 14.5 },
        { scale: 1 / 4, ms: 52 },
      ]),
    ).toBeCloseTo(802, 9);
  });

  it('with one probe counts all of its time as per area (an overstatement, never an understatement)', () => {
    expect(predictFrameMs([{ scale: 1 / 64, ms: 3 }])).toBe(3 * 4096);
  });

  it('never predicts less than the fixed cost when the larger probe was quicker (noise)', () => {
    expect(
      predictFrameMs([
        { scale: 1 / 16, ms: 10 },
        { scale: 1 / 8, ms: 9 },
      ]),
    ).toBe(9);
  });
});
