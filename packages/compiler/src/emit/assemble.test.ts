import { describe, expect, it } from 'vitest';
import { compileGraph } from '../compile.js';
import { sampleDocument } from '../sample.js';
import { glslangErrors, wrapShadertoy } from '../../testing/glslang.js';
import { DEFAULT_FEATURES, type ShaderFeatures } from '../types.js';
import { assembleShader, parseTemplateUniforms, shadertoySceneInputs, TEMPLATE_UNIFORMS } from './assemble.js';
import { glslFloat } from './format.js';
import { normalizeFeatures } from './variant.js';

// A hand-written scene that follows the CompileResult.sceneCode contract: a sphere and a box over a plane.
const SCENE = `// hand-written test scene
uniform vec4 sg_P[2];
uniform vec4 sg_B[1];
uniform float sg_time;
float sdSphere(vec3 p, float r) { return length(p) - r; }
struct SgMaterial { vec3 color; float reflectivity; float roughness; float metalness; vec3 emission; };
float sdScene(vec3 p) {
  vec3 q = abs(p - sg_P[1].xyz) - vec3(sg_P[1].w);
  float b = length(max(q, 0.0)) + min(max(q.x, max(q.y, q.z)), 0.0);
  return min(min(sdSphere(p - sg_P[0].xyz, sg_P[0].w), b), p.y);
}
SgMaterial sceneMaterial(vec3 p) { return SgMaterial(vec3(0.8), 0.3, 0.5, 0.0, vec3(0.0)); }
`;
const INFO = { paramVec4Count: 2, boundVec4Count: 1, bounded: false };
const TOY_VALUES = { sceneBound: null, stepFactor: 1 };
// The scene as the shadertoy target takes it: its inputs as constants, line for line.
const TOY_SCENE = SCENE.split('\n')
  .map((line, i) =>
    i >= 1 && i <= 3
      ? shadertoySceneInputs(2, 1, new Float32Array([0, 1, 0, 1, 2, 0.5, 0, 0.5]), new Float32Array(4))[i - 1]
      : line,
  )
  .join('\n');

const shadertoyHarness = wrapShadertoy;

function check(
  target: 'webgl1' | 'webgl2' | 'shadertoy',
  features: ShaderFeatures,
  scene = SCENE,
  info: typeof INFO & { ground?: boolean } = INFO,
) {
  if (target === 'shadertoy' && scene === SCENE) scene = TOY_SCENE;
  const { code, sceneLineOffset } = assembleShader(
    scene,
    info,
    target,
    features,
    target === 'shadertoy' ? TOY_VALUES : undefined,
  );
  expect(
    glslangErrors(target === 'shadertoy' ? shadertoyHarness(code) : code),
    `${target} ${JSON.stringify(features)}`,
  ).toBeNull();
  // Ends with a newline (drivers warn about a directive at end of file otherwise).
  expect(code.endsWith('}\n')).toBe(true);
  // The variant's conditionals are resolved: none is left for the driver.
  expect(code).not.toMatch(
    /^#(el)?if.*SG_(MODE|CLASSIC|SHADOWS|AO|SSS|GLOW|FOG|DOF|CONE|BOUNDS|REFLECTION_BOUNCES|SHADERTOY)/m,
  );
  // The scene's first line sits exactly at sceneLineOffset.
  expect(code.split('\n')[sceneLineOffset - 1]).toBe(scene.split('\n')[0]);
  return code;
}

describe('assembleShader', () => {
  it('compiles as GLSL ES 1.00 and 3.00 for every code-changing feature', () => {
    const variants: Partial<ShaderFeatures>[] = [
      {},
      { reflectionBounces: 0 },
      { reflectionBounces: 3 },
      { aaSamples: 4 },
      { aaSamples: 9 },
      { countEvals: true },
      { maxStepsCap: 64 },
      ...(['depth', 'steps', 'normals', 'quality'] as const).flatMap((mode) => [{ mode }, { mode, classic: true }]),
      { classic: true },
      { classic: true, reflectionBounces: 0, shadows: false, ao: false, fog: false },
      { shadows: false, ao: false, fog: false, reflectionBounces: 0 },
      { shadows: false, ao: false, reflectionBounces: 2 },
      { sss: true, glow: true, dof: true, coneEpsilon: true },
      { classic: true, sss: true, glow: true, dof: true },
      { bounds: 'on' },
      { bounds: 'off', classic: true },
      { lighting: 'pbr' },
      { lighting: 'pbr', sky: true, lights: 4 },
      { lighting: 'pbr', classic: true, sky: true, lights: 3, reflectionBounces: 0 },
      { sky: true, lights: 2, shadows: false },
      { lighting: 'pbr', lights: 4, sss: true, shadows: false, ao: false },
    ];
    for (const v of variants) {
      const f = { ...DEFAULT_FEATURES, ...v };
      check('webgl1', f);
      check('webgl2', f);
    }
  });

  it('specializes the lighting model, sky and light count (uniform values never change the code)', () => {
    const classic = check('webgl2', DEFAULT_FEATURES);
    const pbr = check('webgl2', { ...DEFAULT_FEATURES, lighting: 'pbr', sky: true, lights: 3 });
    // Phong's exponent only in the classic model; GGX and the sky only in their variant.
    expect(classic).toContain('uniform float sg_shininess;');
    expect(classic).not.toContain('sg_envBrdf');
    expect(classic).not.toContain('sg_skyZenith');
    expect(classic).toContain('#define SG_LIGHTS 1');
    expect(pbr).not.toContain('sg_shininess');
    expect(pbr).toContain('float ggx = a2 / (3.14159265 * dd * dd);');
    expect(pbr).toContain('uniform vec3 sg_skyZenith;');
    expect(pbr).toContain('#define SG_LIGHTS 3');
    expect(pbr).toContain('uniform vec4 sg_lights[8];');
  });

  it('holds only the code of its variant', () => {
    const fast = check('webgl2', DEFAULT_FEATURES);
    const classic = check('webgl2', { ...DEFAULT_FEATURES, classic: true });
    // The fast march over-relaxes; the classic one steps 0.7 f.
    expect(fast).toContain('sg_relax(radius, prevRadius, stepLength)');
    // The march holds one copy of the scene (each call of sg_marchMap is one) and no secant finish
    // (SwiftShader runs a loop's whole body at every step: it cost a quarter of the frame).
    const march = fast.slice(fast.indexOf('SgHit sg_march('), fast.indexOf('vec4 sg_normal('));
    expect(march.match(/sg_marchMap\(/g)?.length).toBe(1);
    expect(march).not.toContain('probe');
    // Uniforms the loops read are copied to globals once a sample (sg_loadFast).
    expect(fast).toContain('sg_stepLip = sg_stepScale * sg_stepFactor;');
    expect(march).not.toContain('sg_maxSteps');
    expect(fast).not.toContain('SG_CLASSIC_STEP * abs(d)');
    expect(classic).toContain('float radius = SG_CLASSIC_STEP * abs(d);');
    expect(classic).not.toContain('sg_relax(radius, prevRadius, stepLength)');
    // Tetrahedral normals (4 evaluations) against central differences (6).
    expect(fast).toContain('for (int i = SG_ZERO; i < 4; i++) {');
    expect(classic).toContain('for (int i = SG_ZERO; i < 6; i++) {');
    // Effects off: their calls are gone; on: present.
    expect(fast).not.toContain('sg_subsurface(p, rd, n, d0)');
    expect(check('webgl2', { ...DEFAULT_FEATURES, sss: true })).toContain('sg_subsurface(p, rd, n, d0)');
    const bare = check('webgl2', { ...DEFAULT_FEATURES, shadows: false, ao: false, fog: false });
    for (const call of [
      'sg_softShadow(p',
      'sg_ambientOcclusion(p',
      'sg_fogKeep(h.t)',
      'sg_concentricDisk(lens)',
      'h.closest / max',
    ])
      expect(bare, call).not.toContain(call);
    expect(check('webgl2', { ...DEFAULT_FEATURES, dof: true })).toContain('sg_concentricDisk(lens)');
    // Depth mode: no shading at all.
    const depth = check('webgl2', { ...DEFAULT_FEATURES, mode: 'depth' });
    expect(depth).toContain('return vec3(h.hit ? clamp(h.t / sg_depthRange, 0.0, 1.0) : 1.0);');
    expect(depth).not.toContain('sg_light(mat.rgb');
    expect(depth).not.toContain('sg_heat(h.steps');
  });

  it('starts each target with its header', () => {
    expect(check('webgl2', DEFAULT_FEATURES).startsWith('#version 300 es\n')).toBe(true);
    expect(check('webgl1', DEFAULT_FEATURES).startsWith('#version 100\n')).toBe(true);
    expect(check('shadertoy', DEFAULT_FEATURES)).toContain('void mainImage(out vec4 fragColor, in vec2 fragCoord)');
  });

  it('turns features into defines and nothing else into code', () => {
    const a = check('webgl2', {
      ...DEFAULT_FEATURES,
      reflectionBounces: 2,
      aaSamples: 9,
      countEvals: true,
      maxStepsCap: 300,
    });
    expect(a).toContain('#define SG_REFLECTION_BOUNCES 2');
    expect(a).toContain('#define SG_AA_GRID 3');
    expect(a).toContain('#define SG_COUNT_EVALS');
    expect(a).toContain('#define SG_MAX_STEPS_CAP 300');
    const b = check('webgl2', DEFAULT_FEATURES);
    expect(b).not.toContain('#define SG_COUNT_EVALS');
  });

  it('bakes every uniform as a constant for shadertoy', () => {
    const code = assembleShader(TOY_SCENE, INFO, 'shadertoy', DEFAULT_FEATURES, {
      ...TOY_VALUES,
      uniforms: { sg_eye: [1, 2, 3], sg_fogDensity: 0.25, sg_shadowMaxDist: 8 },
    });
    expect(code.code).not.toMatch(/^\s*uniform /m);
    expect(code.code).toContain('const vec4 sg_P[2] = vec4[2](vec4(0.0, 1.0, 0.0, 1.0), vec4(2.0, 0.5, 0.0, 0.5));');
    expect(code.code).toContain('const vec3 sg_eye = vec3(1.0, 2.0, 3.0);');
    expect(code.code).toContain('const float sg_fogDensity = 0.25;');
    expect(code.code).toContain('const float sg_shadowMaxDist = 8.0;');
    // The lights, an array: light 0 is the renderer's default light, the others are unused.
    expect(code.code).toContain(
      'const vec4 sg_lights[8] = vec4[8](vec4(0.5, 0.8, 0.33, 0.0), vec4(1.0, 1.0, 1.0, 16.0), vec4(0.0, 1.0, 0.0, 0.0)',
    );
    expect(code.code).toContain('#define sg_time iTime');
    expect(code.code).toContain('#define sg_resolution iResolution.xy');
    expect(glslangErrors(shadertoyHarness(code.code))).toBeNull();
  });

  it('marches inside the bound only for bounded scenes (bounds auto) or bounds on', () => {
    const startsAtEntry = 'tmin = tEnter;';
    const bounded = assembleShader(TOY_SCENE, { ...INFO, bounded: true }, 'shadertoy', DEFAULT_FEATURES, {
      ...TOY_VALUES,
      sceneBound: [0, 1, 0, 3],
    }).code;
    expect(bounded).toContain(startsAtEntry);
    expect(bounded).toContain('const vec4 sg_sceneBound = vec4(0.0, 1.0, 0.0, 3.0);');
    expect(assembleShader(TOY_SCENE, INFO, 'shadertoy', DEFAULT_FEATURES, TOY_VALUES).code).not.toContain(
      startsAtEntry,
    );
    expect(assembleShader(SCENE, INFO, 'webgl2', { ...DEFAULT_FEATURES, bounds: 'on' }).code).toContain(startsAtEntry);
    expect(
      assembleShader(SCENE, { ...INFO, bounded: true }, 'webgl2', { ...DEFAULT_FEATURES, bounds: 'off' }).code,
    ).not.toContain(startsAtEntry);
  });

  it('is deterministic', () => {
    expect(assembleShader(SCENE, INFO, 'webgl2', DEFAULT_FEATURES).code).toBe(
      assembleShader(SCENE, INFO, 'webgl2', DEFAULT_FEATURES).code,
    );
  });

  it('assembles real compiled scenes for all three targets', () => {
    for (const kind of ['sdf.torus', 'op.smoothUnion', 'domain.repeat', 'value.time']) {
      const r = compileGraph(sampleDocument(kind), { target: 'webgl2' });
      expect(r.ok, kind).toBe(true);
      for (const t of ['webgl1', 'webgl2', 'shadertoy'] as const) {
        const a = r.assemble(t, { reflectionBounces: 2, aaSamples: 4 });
        expect(glslangErrors(t === 'shadertoy' ? shadertoyHarness(a.code) : a.code), `${kind} ${t}`).toBeNull();
        expect(a.code.split('\n')[a.sceneLineOffset - 1]).toBe(r.sceneCode.split('\n')[0]);
      }
    }
  });

  it('emits the shadertoy scene with its inputs as constants, line for line with the uniform scene', () => {
    const doc = sampleDocument('op.smoothUnion');
    const r = compileGraph(doc, { target: 'webgl2' });
    const a = r.assemble('shadertoy');
    expect(a.code).not.toMatch(/^\s*uniform /m);
    const toy = a.code.split('\n').slice(a.sceneLineOffset - 1);
    const lines = r.sceneCode.split('\n').slice(0, -1);
    // Only the three input lines differ, so the scene's lineMap holds for both.
    lines.forEach((line, i) => {
      if (i < 1 || i > 3) expect(toy[i], `line ${i + 1}`).toBe(line);
    });
    const params = r.packUniforms(doc, 0).params;
    const vec4s = Array.from(
      { length: r.paramVec4Count },
      (_, i) => `vec4(${Array.from(params.subarray(4 * i, 4 * i + 4), glslFloat).join(', ')})`,
    );
    expect(toy[1]).toBe(`const vec4 sg_P[${r.paramVec4Count}] = vec4[${r.paramVec4Count}](${vec4s.join(', ')});`);
    expect(toy[2]).toMatch(
      new RegExp(`^const vec4 sg_B\\[${r.boundVec4Count}\\] = vec4\\[${r.boundVec4Count}\\]\\(vec4\\(`),
    );
    expect(toy[3]).toBe('#define sg_time iTime');
  });
});

describe('template uniforms', () => {
  it('reads every declaration with a default or a shadertoy expression', () => {
    const names = TEMPLATE_UNIFORMS.map((u) => u.name);
    expect(names).toContain('sg_eye');
    expect(names).toContain('sg_fogDensity');
    expect(new Set(names).size).toBe(names.length);
    expect(TEMPLATE_UNIFORMS.find((u) => u.name === 'sg_fogDensity')?.value).toEqual([0.05]);
    expect(TEMPLATE_UNIFORMS.find((u) => u.name === 'sg_resolution')?.shadertoy).toBe('iResolution.xy');
    for (const u of TEMPLATE_UNIFORMS) expect(u.doc.length, u.name).toBeGreaterThan(3);
  });

  it('rejects a malformed declaration', () => {
    expect(() => parseTemplateUniforms('uniform float sg_x;')).toThrow(/cannot read/);
    expect(() => parseTemplateUniforms('uniform vec3 sg_x; // 1, 2 | two components')).toThrow(/bad default/);
  });
});

describe('normalizeFeatures', () => {
  it('clamps to what the template supports', () => {
    expect(normalizeFeatures({ ...DEFAULT_FEATURES, reflectionBounces: 7, aaSamples: 5, maxStepsCap: 1e9 })).toEqual({
      ...DEFAULT_FEATURES,
      reflectionBounces: 3,
      aaSamples: 4,
      maxStepsCap: 4096,
    });
    expect(
      normalizeFeatures({
        ...DEFAULT_FEATURES,
        reflectionBounces: -1,
        aaSamples: 16,
        countEvals: true,
        maxStepsCap: 0,
      }),
    ).toEqual({ ...DEFAULT_FEATURES, reflectionBounces: 0, aaSamples: 9, countEvals: true, maxStepsCap: 1 });
    expect(normalizeFeatures({ ...DEFAULT_FEATURES, mode: 'nope' as never, bounds: 'maybe' as never })).toEqual(
      DEFAULT_FEATURES,
    );
  });

  it('turns off what the variant cannot show', () => {
    const lit = { ...DEFAULT_FEATURES, sss: true, glow: true, coneEpsilon: true };
    expect(normalizeFeatures({ ...lit, mode: 'steps' })).toEqual({
      ...DEFAULT_FEATURES,
      mode: 'steps',
      shadows: false,
      ao: false,
      fog: false,
      coneEpsilon: true,
    });
    expect(normalizeFeatures({ ...lit, classic: true }).coneEpsilon).toBe(false);
  });
});
