import { describe, expect, it } from 'vitest';
import { fromPosition, sliderScaleFor, toPosition } from './sliderScale';

describe('slider scales', () => {
  it('puts radius 1 of 0.001..100 near the middle of a log slider (it sat at 1% on the linear one)', () => {
    const s = sliderScaleFor({ min: 0.001, max: 100, step: 0.01 });
    expect(s.kind).toBe('log');
    expect(toPosition(s, 1)).toBeCloseTo(0.6, 6);
    expect(toPosition(s, 0.65)).toBeCloseTo(0.5626, 3);
    expect(fromPosition(s, 0.6)).toBe(1);
    expect(fromPosition(s, 0)).toBe(0.001);
    expect(fromPosition(s, 1)).toBe(100);
    // Every step of the slider stays reachable below the catalog step of 0.01.
    expect(fromPosition(s, 0.1)).toBe(0.00316);
  });

  it('gives ranges through zero a soft (symmetric log) slider with 0 in the middle', () => {
    const s = sliderScaleFor({ min: -1000, max: 1000, step: 0.01 });
    expect(s.kind).toBe('soft');
    expect(toPosition(s, 0)).toBe(0.5);
    expect(toPosition(s, 1)).toBeCloseTo(0.7, 1);
    expect(fromPosition(s, 0.5)).toBe(0);
    expect(fromPosition(s, 1)).toBe(1000);
    expect(fromPosition(s, 0)).toBe(-1000);
    const k = sliderScaleFor({ min: 0, max: 10, step: 0.01 });
    expect(toPosition(k, 0.25)).toBeCloseTo(0.47, 2);
  });

  it('keeps narrow ranges, angles and loop counts linear, and follows an explicit suggestion', () => {
    expect(sliderScaleFor({ min: 0, max: 1, step: 0.01 }).kind).toBe('linear');
    expect(sliderScaleFor({ min: -360, max: 360, step: 1 }).kind).toBe('linear');
    expect(sliderScaleFor({ min: 0, max: 16, step: 1, integer: true }).kind).toBe('linear');
    expect(sliderScaleFor({ min: 1, max: 512, log: true }).kind).toBe('log');
    expect(sliderScaleFor({ min: 0.001, max: 100, log: false }).kind).toBe('linear');
    const lin = sliderScaleFor({ min: 2, max: 16 });
    expect(toPosition(lin, 9)).toBe(0.5);
    expect(fromPosition(lin, 0.5)).toBe(9);
  });

  it('round-trips positions to 3 significant digits everywhere on the log scale', () => {
    const s = sliderScaleFor({ min: 1e-6, max: 0.1, log: true });
    for (let i = 0; i <= 1000; i += 37) {
      const v = fromPosition(s, i / 1000);
      expect(Math.abs(toPosition(s, v) - i / 1000)).toBeLessThan(0.002);
    }
  });
});
