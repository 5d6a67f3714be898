import { describe, expect, it } from 'vitest';
import { serializeDocument, validateGraph } from '@sdfgraph/graph';
import { CATALOG, compileGraph, createEvaluator, DEFAULT_FEATURES, type ShaderFeatures } from '@sdfgraph/compiler';
import { glslangErrors, wrapScene, wrapShadertoy } from '@sdfgraph/compiler/testing/glslang';
import { PRESETS } from './index.js';

/** Variants that together take every branch of the template's conditionals. */
const VARIANTS: Partial<ShaderFeatures>[] = [
  {},
  { classic: true },
  { mode: 'depth' },
  { mode: 'steps', classic: true, countEvals: true },
  { mode: 'normals', classic: true },
  { mode: 'quality', bounds: 'off' },
  { sss: true, glow: true, dof: true, coneEpsilon: true, reflectionBounces: 3, aaSamples: 4 },
  { classic: true, sss: true, glow: true, dof: true, bounds: 'off', reflectionBounces: 0 },
  { shadows: false, ao: false, fog: false, reflectionBounces: 0, bounds: 'on' },
  { countEvals: true },
];

describe.each(PRESETS.map((p) => [p.id, p] as const))('preset %s', (id, preset) => {
  it('is a valid document with a camera, saved as a scene file', async () => {
    const r = validateGraph(preset.document, CATALOG);
    expect(r.ok ? [] : r.errors).toEqual([]);
    expect(preset.document.camera).toBeDefined();
    await expect(serializeDocument(preset.document)).toMatchFileSnapshot(`../scenes/${id}.sdfgraph.json`);
  });

  it('compiles to the committed golden scene code', async () => {
    const r = compileGraph(preset.document, { target: 'snippet' });
    expect(r.diagnostics.filter((d) => d.severity === 'error')).toEqual([]);
    await expect(r.code).toMatchFileSnapshot(`../golden/${id}.snippet.glsl`);
    await expect(compileGraph(preset.document, { target: 'snippet', bake: true }).code).toMatchFileSnapshot(
      `../golden/${id}.snippet-baked.glsl`,
    );
  });

  it('full shaders of every variant pass glslangValidator (GLSL ES 3.00, 1.00 and shadertoy)', () => {
    const r = compileGraph(preset.document, { target: 'webgl2' });
    expect(glslangErrors(r.code)).toBeNull();
    expect(glslangErrors(wrapScene(r.sceneCode, '100'))).toBeNull();
    for (const v of VARIANTS) {
      for (const target of ['webgl2', 'webgl1', 'shadertoy'] as const) {
        const code = r.assemble(target, v).code;
        expect(
          glslangErrors(target === 'shadertoy' ? wrapShadertoy(code) : code),
          `${target} ${JSON.stringify(v)}`,
        ).toBeNull();
      }
    }
  }, 120_000);

  it('the camera looks at a surface (CPU ray from eye to target hits)', () => {
    const ev = createEvaluator(preset.document);
    expect(ev.ok).toBe(true);
    if (!ev.ok) return;
    const { eye, target } = preset.document.camera!;
    const hit = ev.value.raycast(eye, [target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]], {
      maxSteps: 512,
      maxDistance: 100,
      epsilon: 1e-3,
    });
    expect(hit).not.toBeNull();
  });
});

// The template is shared by every preset, so it is snapshot once per target (and once for the classic
// march), on paper-menger: a bounded scene over a split-off ground plane. A template change then
// reads as one diff per target; the scenes' own code is in each preset's snippet golden.
describe('the assembled ray-march shader', () => {
  const menger = PRESETS.find((p) => p.id === 'paper-menger')!.document;

  it('is the committed golden shader for each target and for the classic march', async () => {
    for (const target of ['webgl2', 'webgl1', 'shadertoy'] as const) {
      await expect(compileGraph(menger, { target }).code).toMatchFileSnapshot(`../golden/template.${target}.glsl`);
    }
    await expect(compileGraph(menger, { target: 'webgl2', features: { classic: true } }).code).toMatchFileSnapshot(
      '../golden/template.webgl2-classic.glsl',
    );
  });

  it('keeps the default fast colour shader small', () => {
    // 40,240 bytes before variants (every option a uniform, every branch compiled in, comments and all);
    // 16,639 with the material struct and the loop over lights (issue 18).
    const code = compileGraph(menger, { target: 'webgl2', features: DEFAULT_FEATURES }).code;
    expect(code.length).toBeLessThan(17_000);
  });
});
