import { describe, expect, it } from 'vitest';
import { Pass } from './pass.js';

/** Every tile of a pass drawn with `pixels` a tile, as a coverage count per pixel. */
function cover(width: number, height: number, pixels: (i: number) => number): number[] {
  const pass = new Pass({ width, height }, 0, {}, 1, false, false);
  const hits = new Array<number>(width * height).fill(0);
  for (let i = 0; !pass.done; i++) {
    const t = pass.nextTile(pixels(i));
    expect(t.width * t.height).toBeGreaterThan(0);
    for (let y = t.y; y < t.y + t.height; y++) for (let x = t.x; x < t.x + t.width; x++) hits[y * width + x]++;
  }
  return hits;
}

describe('Pass', () => {
  it('covers every pixel exactly once whatever the tile sizes (bands, runs of a row, growing and shrinking)', () => {
    for (const sizes of [
      () => 64,
      () => 7,
      (i: number) => 16 * 8 ** Math.min(i, 3),
      (i: number) => (i % 2 ? 5 : 900),
      () => 1e9,
    ]) {
      expect(new Set(cover(97, 31, sizes))).toEqual(new Set([1]));
    }
  });
  it('weights frame n by 1 / (n + 1), the running mean', () => {
    expect(new Pass({ width: 1, height: 1 }, 3, {}, 1, false, false).weight).toBe(0.25);
  });
});
