import { describe, expect, it } from 'vitest';
import { cssRgb, gradientOf, heat, qualityRamp } from './modeLegend';

describe('view mode colour maps (as shaders/raymarch/common.glsl draws them)', () => {
  it('steps: dark blue at 0, cyan, green, yellow, red at the top, white beyond', () => {
    expect(heat(0)).toEqual([0.05, 0.05, 0.3]);
    expect(heat(0.25)).toEqual([0, 1, 1]);
    expect(heat(0.5)).toEqual([0, 1, 0]);
    expect(heat(0.75)).toEqual([1, 1, 0]);
    expect(heat(1)).toEqual([1, 0, 0]);
    expect(heat(1.01)).toEqual([1, 1, 1]);
  });

  it('quality: green where the distance is exact, yellow at 0.25, red from 1', () => {
    expect(qualityRamp(0).map((v) => +v.toFixed(3))).toEqual([0.1, 0.75, 0.2]);
    expect(qualityRamp(0.25).map((v) => +v.toFixed(3))).toEqual([1, 0.9, 0.1]);
    expect(qualityRamp(1).map((v) => +v.toFixed(3))).toEqual([0.9, 0.1, 0.1]);
    expect(qualityRamp(3)).toEqual(qualityRamp(1));
  });

  it('writes CSS colours and gradients', () => {
    expect(cssRgb([1, 0.5, 0])).toBe('rgb(255 128 0)');
    expect(gradientOf(heat, 1, 2)).toBe('linear-gradient(to right, rgb(13 13 77) 0.0%, rgb(255 0 0) 100.0%)');
  });
});
