import { describe, expect, it } from 'vitest';
import type { Light } from '@sdfgraph/graph';
import { lightFeatures, lightUniforms } from './lights.js';
import { DEFAULT_RENDER_OPTIONS, featuresDiffer, featuresOf, normalizeOptions } from './options.js';

const o = DEFAULT_RENDER_OPTIONS;
const sun: Light = {
  type: 'directional',
  direction: [-0.5, 0.8, 0.3],
  color: [1, 0.5, 0.25],
  intensity: 2,
  shadows: true,
  softness: 12,
};
const lamp: Light = {
  type: 'point',
  position: [2, 3, 1],
  color: [1, 0, 0],
  intensity: 4,
  shadows: false,
  softness: 16,
};

describe('scene lights as uniforms and variants', () => {
  it('without lights, are the render options single light, so version 1 scenes draw as before', () => {
    const u = lightUniforms(o, undefined);
    expect(Array.from(u.subarray(0, 8))).toEqual(
      [...o.lightDirection, 0, ...o.lightColor, o.shadowSoftness].map((x) => Math.fround(x)),
    );
    // Unused lights: pointing up (no NaN from a zero direction), no colour, no shadow.
    expect(Array.from(u.subarray(8, 16))).toEqual([0, 1, 0, 0, 0, 0, 0, 0]);
    expect(lightFeatures(o, undefined)).toEqual({ lights: 1, shadows: true });
    expect(lightFeatures(normalizeOptions({ shadows: false }), undefined)).toEqual({ lights: 1, shadows: false });
  });

  it('pack each light as (direction or position, type) and (colour times intensity, softness or 0 without shadow)', () => {
    const u = Array.from(lightUniforms(o, [sun, lamp]));
    expect(u.slice(0, 8)).toEqual([-0.5, 0.8, 0.3, 0, 2, 1, 0.5, 12].map((x) => Math.fround(x)));
    expect(u.slice(8, 16)).toEqual([2, 3, 1, 1, 4, 0, 0, 0]);
    expect(u.length).toBe(32);
  });

  it('recompile only for the light count and whether any shadow is cast, never for a value', () => {
    const base = featuresOf(o, [sun, lamp]);
    expect(base.lights).toBe(2);
    // Colour, intensity, place and softness are uniforms: the same variant.
    const moved: Light[] = [
      { ...sun, color: [0, 1, 0], intensity: 7, softness: 40 },
      { ...lamp, position: [-4, 1, 0] },
    ];
    expect(featuresDiffer(o, o, [sun, lamp], moved)).toBe(false);
    expect(featuresOf(o, moved)).toEqual(base);
    // A light more, or no light casting a shadow, is other code.
    expect(featuresDiffer(o, o, [sun, lamp], [sun, lamp, sun])).toBe(true);
    expect(featuresOf(o, [{ ...sun, shadows: false }, lamp]).shadows).toBe(false);
    // Removing every light goes back to the options' light, which is other code than two lights.
    expect(featuresOf(o, []).lights).toBe(1);
    expect(featuresDiffer(o, o, [sun, lamp], undefined)).toBe(true);
  });

  it('make the lighting model and the sky variant constants, the sky colours uniforms', () => {
    const pbr = normalizeOptions({ lighting: 'pbr', sky: true });
    expect(featuresOf(pbr).lighting).toBe('pbr');
    expect(featuresOf(pbr).sky).toBe(true);
    expect(featuresDiffer(o, pbr)).toBe(true);
    expect(featuresDiffer(pbr, normalizeOptions({ skyHorizon: [1, 0, 0], skyZenith: [0, 0, 1] }, pbr))).toBe(false);
  });
});
