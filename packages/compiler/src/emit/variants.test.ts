import { describe, expect, it } from 'vitest';
import { compileGraph } from '../compile.js';
import { DEFAULT_FEATURES, type ShaderFeatures } from '../types.js';
import { TEMPLATE_UNIFORMS } from './assemble.js';

// A sphere over a ground plane, which the compiler splits off (SG_GROUND), so that every part of
// the template is in play.
const scene = compileGraph(
  {
    format: 'sdfgraph',
    version: 1,
    name: 'ball over ground',
    nodes: [
      { id: 'ground', kind: 'sdf.plane', params: { normal: [0, 1, 0], offset: 0 }, position: { x: 0, y: 0 } },
      { id: 'ball', kind: 'sdf.sphere', params: { radius: 0.75 }, position: { x: 0, y: 100 } },
      { id: 'up', kind: 'domain.translate', params: { offset: [0, 1, 0] }, position: { x: 200, y: 100 } },
      { id: 'all', kind: 'op.unionN', params: {}, position: { x: 400, y: 0 } },
      { id: 'out', kind: 'scene.output', params: {}, position: { x: 600, y: 0 } },
    ],
    edges: [
      { from: { node: 'ball', port: 'out' }, to: { node: 'up', port: 'shape' } },
      { from: { node: 'ground', port: 'out' }, to: { node: 'all', port: 'shapes' } },
      { from: { node: 'up', port: 'out' }, to: { node: 'all', port: 'shapes' } },
      { from: { node: 'all', port: 'out' }, to: { node: 'out', port: 'shape' } },
    ],
    output: 'out',
  },
  { target: 'webgl2' },
);

const VARIANTS: Partial<ShaderFeatures>[] = [
  {},
  { classic: true },
  ...(['depth', 'steps', 'normals', 'quality'] as const).map((mode) => ({ mode })),
  { sss: true, glow: true, dof: true, coneEpsilon: true, reflectionBounces: 3, aaSamples: 9 },
  { shadows: false, ao: false, fog: false, reflectionBounces: 0 },
  { classic: true, shadows: false, ao: false, reflectionBounces: 2, bounds: 'off' },
  { lighting: 'pbr', sky: true, lights: 4 },
  { lighting: 'pbr', classic: true, lights: 2, sss: true },
];

/** The template part of an assembled shader (after the scene). */
function templatePart(code: string): string {
  return code.slice(code.indexOf('// ---- Ray-march template'));
}

/** How often `name` occurs as a whole identifier in `code`. */
function uses(code: string, name: string): number {
  return code.match(new RegExp(`\\b${name}\\b`, 'g'))?.length ?? 0;
}

describe('shader variants', () => {
  it('of a scene with a ground split', () => {
    expect(scene.diagnostics).toEqual([]);
    expect(scene.sceneCode).toContain('#define SG_GROUND');
  });

  it('declare only the uniforms their code reads', () => {
    for (const v of VARIANTS) {
      const code = scene.assemble('webgl2', v).code;
      for (const u of TEMPLATE_UNIFORMS) {
        const declared = code.includes(`uniform ${u.type} ${u.name}${u.count === undefined ? '' : `[${u.count}]`};`);
        // Declared means read elsewhere; not declared means not read at all.
        expect(uses(code, u.name) > 1, `${u.name} in ${JSON.stringify(v)}`).toBe(declared);
        if (!declared) expect(uses(code, u.name), `${u.name} in ${JSON.stringify(v)}`).toBe(0);
      }
    }
  });

  it('hold no template function that nothing calls', () => {
    for (const v of VARIANTS) {
      const code = templatePart(scene.assemble('webgl2', v).code);
      for (const [, name] of code.matchAll(/^\w+ (sg_\w+)\(/gm))
        expect(uses(code, name!), `${name} in ${JSON.stringify(v)}`).toBeGreaterThan(1);
    }
  });

  it('hold the code of a mode or an effect only when it is on', () => {
    const has = (v: Partial<ShaderFeatures>, name: string) => uses(scene.assemble('webgl2', v).code, name) > 0;
    expect(has({}, 'sg_heat')).toBe(false);
    expect(has({ mode: 'steps' }, 'sg_heat')).toBe(true);
    expect(has({}, 'sg_qualityRamp')).toBe(false);
    expect(has({ mode: 'quality' }, 'sg_qualityRamp')).toBe(true);
    expect(has({}, 'sg_concentricDisk')).toBe(false);
    expect(has({ dof: true }, 'sg_concentricDisk')).toBe(true);
    expect(has({}, 'sg_subsurface')).toBe(false);
    expect(has({ sss: true }, 'sg_subsurface')).toBe(true);
    expect(has({ shadows: false }, 'sg_softShadow')).toBe(false);
    expect(has({ ao: false }, 'sg_ambientOcclusion')).toBe(false);
    expect(has({ fog: false }, 'sg_fogKeep')).toBe(false);
    expect(has({ mode: 'depth' }, 'sg_light')).toBe(false);
    // The classic march has none of the fast one's machinery, and the other way round.
    for (const fast of ['sg_relax', 'sg_safeRadius', 'sg_normalBall', 'sg_shadowSkip', 'sg_ballExit']) {
      expect(has({}, fast), fast).toBe(true);
      expect(has({ classic: true }, fast), fast).toBe(false);
    }
    expect(has({}, 'SG_CLASSIC_STEP')).toBe(false);
    expect(has({ classic: true }, 'SG_CLASSIC_STEP')).toBe(true);
  });

  it('are much smaller than the template they come from', () => {
    const all = scene.assemble('webgl2', { sss: true, glow: true, dof: true, coneEpsilon: true }).code.length;
    const fast = scene.assemble('webgl2', DEFAULT_FEATURES).code.length;
    const depth = scene.assemble('webgl2', { mode: 'depth' }).code.length;
    expect(fast).toBeLessThan(all);
    expect(depth).toBeLessThan(0.75 * fast);
  });
});
