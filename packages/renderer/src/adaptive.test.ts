import { describe, expect, it } from 'vitest';
import { FIRST_TILE_PIXELS, FrameCost, GUARD_SCALE, STILL_PASS_MS, TILE_MS } from './adaptive.js';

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
    c.observe(512, 4, false);
    expect(c.tilePixels()).toBe(Math.round(TILE_MS / (4 / 512)));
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
