import { describe, expect, it } from 'vitest';
import {
  FIRST_TILE_PIXELS,
  FrameCost,
  GUARD_SCALE,
  MIN_TILE_PIXELS,
  STILL_PASS_MS,
  TILE_LIMIT_MS,
  TILE_MS,
} from './adaptive.js';

/** A cost model that has timed one tile at `msPerPixel` (after the untimed first tile). */
function learnt(msPerPixel: number, pixels = 20_000): FrameCost {
  const c = new FrameCost();
  c.observe(FIRST_TILE_PIXELS, 800, false);
  c.observe(pixels, msPerPixel * pixels, false);
  return c;
}

describe('FrameCost', () => {
  const frame = { width: 800, height: 600, budgetMs: 33, minScale: 0.35 };
  it('does not time the first tile after a reset (drivers finish compiling on the first draw)', () => {
    const c = new FrameCost();
    c.observe(FIRST_TILE_PIXELS, 900, false);
    expect(c.perPixelMs).toBeNull();
    expect(c.tilePixels()).toBe(FIRST_TILE_PIXELS);
  });
  it('sizes tiles to TILE_MS, growing at most eightfold a tile', () => {
    const c = new FrameCost();
    c.observe(64, 800, false);
    c.observe(64, 1, false);
    // 1 ms for 64 pixels would allow 1536 pixels; growth caps it at 8 x 64.
    expect(c.tilePixels()).toBe(512);
    // The quickest tile (1 ms) is the wait: 3 ms of drawing for 512 pixels allows 4096.
    c.observe(512, 4, false);
    expect(c.tilePixels()).toBe(Math.round(TILE_MS / (3 / 512)));
  });
  /**
   * A fake clock: each tile takes `waitMs` (fence polled from later tasks, queued behind other
   * contexts) plus `msPerPixel` a pixel of drawing. Returns each tile's size and drawing time.
   */
  function drawTiles(waitMs: number, msPerPixel: number, tiles: number) {
    const c = new FrameCost();
    const drawn: { pixels: number; drawMs: number }[] = [];
    for (let i = 0; i < tiles; i++) {
      const pixels = c.tilePixels();
      drawn.push({ pixels, drawMs: pixels * msPerPixel });
      c.observe(pixels, waitMs + pixels * msPerPixel, false);
    }
    return drawn;
  }
  it('does not count a wait that does not grow with the tile as drawing: tiles grow to TILE_MS of drawing', () => {
    // SwiftShader in the editor while the live view draws: 30 ms of wait a tile, 1e-4 ms a pixel.
    // Counting the wait as drawing kept every tile at MIN_TILE_PIXELS (a 64 x 48 frame: 192 tiles).
    const drawn = drawTiles(30, 1e-4, 12);
    expect(drawn[1]!.pixels).toBe(FIRST_TILE_PIXELS);
    expect(drawn.slice(2, 6).map((d) => d.pixels)).toEqual([128, 256, 512, 1024]);
    expect(drawn.at(-1)!.pixels).toBeGreaterThan(50 * MIN_TILE_PIXELS);
    expect(drawn.every((d) => d.drawMs <= TILE_MS)).toBe(true);
    // Without a wait: 8x a tile while a tile is cheap, then TILE_MS of drawing (24 / 1e-4 pixels).
    const quick = drawTiles(0.5, 1e-4, 8).map((d) => d.pixels);
    expect(quick.at(-1)).toBeGreaterThan(0.9 * (TILE_MS / 1e-4));
    expect(quick.at(-1)).toBeLessThan(1.1 * (TILE_MS / 1e-4));
  });
  it("keeps a costly shader's draws near TILE_MS, and none past twice TILE_LIMIT_MS", () => {
    // 2e-3 ms a pixel, no wait: 12 000 pixels make TILE_MS.
    const drawn = drawTiles(0, 2e-3, 10);
    expect(drawn.at(-1)!.pixels).toBeGreaterThan(0.9 * (TILE_MS / 2e-3));
    expect(drawn.at(-1)!.drawMs).toBeLessThan(1.1 * TILE_MS);
    expect(Math.max(...drawn.map((d) => d.drawMs))).toBeLessThanOrEqual(TILE_LIMIT_MS);
    // A millisecond a pixel (worst-case settings): the first tile is already long, one probe doubles
    // it, then no draw is past TILE_LIMIT_MS.
    const slow = drawTiles(0, 1, 20).map((d) => d.drawMs);
    expect(Math.max(...slow)).toBe(2 * FIRST_TILE_PIXELS);
    expect(Math.max(...slow.slice(4))).toBeLessThanOrEqual(TILE_LIMIT_MS);
    // A wait past TILE_LIMIT_MS (a loaded machine) still lets tiles grow.
    expect(drawTiles(120, 1e-4, 12).at(-1)!.pixels).toBeGreaterThan(50 * MIN_TILE_PIXELS);
  });
  it('trusts an estimate only from two tiles worth of timed work, or a whole pass', () => {
    const c = new FrameCost();
    c.observe(64, 800, false);
    c.observe(64, 2, false);
    expect(c.trusted).toBe(false);
    c.observe(512, TILE_MS, false);
    expect(c.trusted).toBe(false);
    c.observe(512, TILE_MS, false);
    expect(c.trusted).toBe(true);
    // The average over the timed tiles, not the last one: a tile slowed by a busy machine decides less.
    expect(c.perPixelMs).toBeCloseTo((2 + 2 * TILE_MS) / (64 + 1024));
    const fast = new FrameCost();
    fast.observe(64, 5, true);
    fast.observe(480_000, 3, true);
    expect(fast.trusted).toBe(true);
  });
  it('keeps a still view at full scale whenever a full pass fits STILL_PASS_MS (SwiftShader: about 1.3 s)', () => {
    const c = learnt(1300 / (800 * 600));
    expect(c.scale({ ...frame, interactive: false, current: 0.25 })).toBe(1);
  });
  it('lowers a still view only as far as a pass fits STILL_PASS_MS, and only to the guard scale below minScale', () => {
    // A full pass of 3.5 x STILL_PASS_MS: scale 0.53 fits, 0.5 on the 1/16 grid.
    const slow = learnt((3.5 * STILL_PASS_MS) / (800 * 600));
    expect(slow.scale({ ...frame, interactive: false, current: 1 })).toBe(0.5);
    // A millisecond a pixel: minScale passes take a minute, a 1/16 pass 1.9 s.
    expect(learnt(1).scale({ ...frame, interactive: false, current: 1 })).toBe(1 / 16);
    // Ten (worst-case settings at 4 pixels a CSS pixel): not even 1/16 fits, so the guard scale.
    expect(learnt(10).scale({ ...frame, interactive: false, current: 1 })).toBe(GUARD_SCALE);
  });
  it('while moving, drops at once to fit the budget and climbs one quantum a pass', () => {
    const c = learnt((3.5 * 33) / (800 * 600));
    expect(c.scale({ ...frame, interactive: true, current: 1 })).toBe(0.5);
    const fast = learnt(1e-6);
    expect(fast.scale({ ...frame, interactive: true, current: 0.5 })).toBe(0.5625);
  });
  it('with an unknown cost keeps the current scale while moving and provisionally full scale while still', () => {
    const c = new FrameCost();
    expect(c.scale({ ...frame, interactive: true, current: 0.375 })).toBe(0.375);
    expect(c.scale({ ...frame, interactive: false, current: 0.375 })).toBe(1);
  });
  it('suspect keeps the estimate but quarters the next tile and withdraws trust', () => {
    const c = learnt(1e-4);
    const before = c.tilePixels();
    c.suspect();
    expect(c.tilePixels()).toBe(Math.round(before / 4));
    expect(c.trusted).toBe(false);
    expect(c.perPixelMs).toBeCloseTo(1e-4);
  });
});
