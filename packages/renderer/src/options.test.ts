import { DEFAULT_FEATURES, TEMPLATE_UNIFORMS } from '@sdfgraph/compiler';
import { describe, expect, it } from 'vitest';
import { documentFeatures } from './frameUniforms.js';
import {
  DEFAULT_RENDER_OPTIONS,
  featuresDiffer,
  featuresOf,
  normalizeOptions,
  optionsFromSettings,
  optionUniforms,
  RENDER_OPTION_TABLE,
  withCodeOptionsOf,
} from './options.js';

describe('render options', () => {
  it('takes uniform-backed defaults from the template and feature defaults from the compiler', () => {
    expect(DEFAULT_RENDER_OPTIONS.fogDensity).toBe(0.05);
    expect(DEFAULT_RENDER_OPTIONS.mode).toBe('color');
    expect(DEFAULT_RENDER_OPTIONS.reflectionBounces).toBe(DEFAULT_FEATURES.reflectionBounces);
    for (const d of RENDER_OPTION_TABLE) {
      if (!d.uniform) continue;
      const u = TEMPLATE_UNIFORMS.find((x) => x.name === d.uniform);
      expect(u, d.key).toBeDefined();
    }
  });

  it('maps every option default back to the template default uniform value', () => {
    const u = optionUniforms(DEFAULT_RENDER_OPTIONS);
    for (const t of TEMPLATE_UNIFORMS) {
      if (!(t.name in u)) continue;
      const v = u[t.name];
      const asArray = Array.isArray(v) ? v : [typeof v === 'boolean' ? Number(v) : v];
      expect(asArray, t.name).toEqual(t.value);
    }
  });

  it('describes every option for the editor', () => {
    for (const d of RENDER_OPTION_TABLE) {
      expect(d.label.length, d.key).toBeGreaterThan(1);
      expect(d.doc.length, d.key).toBeGreaterThan(10);
      expect(d.default, d.key).toBeDefined();
    }
    expect(new Set(RENDER_OPTION_TABLE.map((d) => d.key)).size).toBe(RENDER_OPTION_TABLE.length);
  });

  it('clamps, rounds, snaps and ignores bad values', () => {
    const o = normalizeOptions({
      smoothing: 5,
      maxSteps: 12.6,
      aaSamples: 5,
      mode: 'nope' as never,
      fogColor: [2, -1, 0.5],
      lightDirection: [0, 0, 0],
      reflectionBounces: 9,
    });
    expect(o.smoothing).toBe(1);
    expect(o.maxSteps).toBe(13);
    expect(o.aaSamples).toBe(4);
    expect(o.mode).toBe('color');
    expect(o.fogColor).toEqual([1, 0, 0.5]);
    expect(o.lightDirection).toEqual(DEFAULT_RENDER_OPTIONS.lightDirection);
    expect(o.reflectionBounces).toBe(3);
    expect(normalizeOptions({ epsilon: Number.NaN }).epsilon).toBe(DEFAULT_RENDER_OPTIONS.epsilon);
  });

  it('knows which options change code', () => {
    const a = normalizeOptions({});
    expect(featuresOf(a)).toEqual(DEFAULT_FEATURES);
    // Values that vary smoothly stay uniforms: no recompile while a strength stays above 0.
    expect(
      featuresDiffer(
        a,
        normalizeOptions({ fogDensity: 0.3, aoStrength: 7, lightDirection: [1, 1, 0], epsilon: 0.01, maxSteps: 50 }),
      ),
    ).toBe(false);
    for (const change of [
      { aaSamples: 9 },
      { countEvals: true },
      { mode: 'steps' },
      { classic: true },
      { shadows: false },
      { aoStrength: 0 },
      { fogDensity: 0 },
      { sssStrength: 0.5 },
      { glowStrength: 1 },
      { aperture: 0.2 },
      { coneEpsilon: true },
      { bounds: 'off' },
    ] as const) {
      expect(featuresDiffer(a, normalizeOptions(change)), JSON.stringify(change)).toBe(true);
    }
  });

  it('gives options that draw the same picture the same variant', () => {
    // Outside colour mode nothing is shaded, and the classic march has no cone.
    const depth = normalizeOptions({ mode: 'depth' });
    expect(
      featuresDiffer(depth, normalizeOptions({ mode: 'depth', fogDensity: 0, shadows: false, glowStrength: 2 })),
    ).toBe(false);
    expect(featuresOf(depth)).toMatchObject({ mode: 'depth', shadows: false, ao: false, fog: false });
    expect(
      featuresDiffer(normalizeOptions({ classic: true }), normalizeOptions({ classic: true, coneEpsilon: true })),
    ).toBe(false);
  });

  it('reads the variant of a document from its render block', () => {
    expect(documentFeatures({})).toEqual(DEFAULT_FEATURES);
    expect(documentFeatures({ render: { classic: true, fogDensity: 0, sssStrength: 0.4 } })).toEqual({
      ...DEFAULT_FEATURES,
      classic: true,
      fog: false,
      sss: true,
    });
  });

  it('puts back the code-choosing options only', () => {
    const prev = normalizeOptions({});
    const next = normalizeOptions({ mode: 'normals', aoStrength: 0, ambient: 0.5 });
    const kept = withCodeOptionsOf(next, prev);
    expect(kept).toEqual({ ...next, mode: 'color', aoStrength: prev.aoStrength });
    expect(featuresDiffer(kept, prev)).toBe(false);
  });

  it('caps loop limits at the compiled step cap', () => {
    const u = optionUniforms(normalizeOptions({ maxSteps: 2000, shadowSteps: 900, maxStepsCap: 256 }));
    expect(u.sg_maxSteps).toBe(256);
    expect(u.sg_shadowSteps).toBe(256);
  });

  it('reads a document render block and reports unknown keys', () => {
    const r = optionsFromSettings({ fogDensity: 0.1, wobble: 3 });
    expect(r.options).toEqual({ fogDensity: 0.1 });
    expect(r.unknownKeys).toEqual(['wobble']);
  });
});
