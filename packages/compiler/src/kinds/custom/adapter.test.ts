import type { GlslDefinition, SceneDocument, Vec3 } from '@sdfgraph/graph';
import { describe, expect, it } from 'vitest';
import { glslangErrors } from '../../../testing/glslang.js';
import { compileGraph, compileProgram } from '../../compile.js';
import { createEvaluator } from '../../evaluator.js';
import { compileCustom } from './adapter.js';

const GYROID = [
  'float f(vec3 p) {',
  '  vec3 q = p * scale;',
  '  float g = abs(dot(sin(q), cos(q.yzx))) / scale - 0.03;',
  '  return max(length(p) - radius, g);',
  '}',
].join('\n');

const gyroidDef = (code = GYROID): GlslDefinition => ({
  id: 'gyroidBall',
  name: 'Gyroid ball',
  params: [
    { name: 'scale', type: 'float', default: 6, min: 1, max: 20 },
    { name: 'radius', type: 'float', default: 0.8, min: 0.1, max: 2 },
    { name: 'tint', type: 'color', default: [1, 0.5, 0.2] },
  ],
  shapes: [],
  glsl: { code, lipschitz: 1.5, bound: { center: [0, 0, 0], radius: 0.8 } },
});

const shellDef: GlslDefinition = {
  id: 'shell',
  name: 'Shell',
  params: [{ name: 'thickness', type: 'float', default: 0.05, min: 0, max: 1 }],
  shapes: ['a'],
  glsl: { code: 'float f(vec3 p) {\n  return abs(a(p)) - thickness;\n}' },
};

const at = { x: 0, y: 0 };
/** A gyroid ball at the origin and a shell around a sphere at x = 2, in one union. */
function scene(code?: string): SceneDocument {
  return {
    format: 'sdfgraph',
    version: 2,
    nodes: [
      { id: 'g', kind: 'def.gyroidBall', params: { scale: 6, radius: 0.8, tint: [1, 0.5, 0.2] }, position: at },
      { id: 'ball', kind: 'sdf.sphere', params: { radius: 0.5 }, position: at },
      { id: 'sh', kind: 'def.shell', params: { thickness: 0.05 }, position: at },
      { id: 'move', kind: 'domain.translate', params: { offset: [2, 0, 0] }, position: at },
      { id: 'u', kind: 'op.union', params: {}, position: at },
      { id: 'out', kind: 'scene.output', params: {}, position: at },
    ],
    edges: [
      { from: { node: 'ball', port: 'out' }, to: { node: 'sh', port: 'a' } },
      { from: { node: 'sh', port: 'out' }, to: { node: 'move', port: 'shape' } },
      { from: { node: 'g', port: 'out' }, to: { node: 'u', port: 'a' } },
      { from: { node: 'move', port: 'out' }, to: { node: 'u', port: 'b' } },
      { from: { node: 'u', port: 'out' }, to: { node: 'out', port: 'shape' } },
    ],
    output: 'out',
    camera: { eye: [0, 1, 4], target: [0, 0, 0], fov: 45 },
    definitions: [gyroidDef(code), shellDef],
  };
}

/** The gyroid ball's distance, written out separately from the body. */
function gyroidBall(p: Vec3, scale = 6, radius = 0.8): number {
  const q = p.map((c) => c * scale);
  const g = Math.abs(
    Math.sin(q[0]) * Math.cos(q[1]) + Math.sin(q[1]) * Math.cos(q[2]) + Math.sin(q[2]) * Math.cos(q[0]),
  );
  return Math.max(Math.hypot(...p) - radius, g / scale - 0.03);
}

describe('the custom GLSL adapter', () => {
  it('prints the body under the compiler name and answers CPU, Lipschitz and bound as declared', () => {
    const r = compileCustom({
      ...gyroidDef().glsl,
      lipschitz: 1.5,
      id: 'gyroidBall',
      name: 'Gyroid ball',
      params: gyroidDef().params,
      shapes: [],
      path: 'definitions[0]',
    });
    if (!r.ok) throw new Error(JSON.stringify(r.diagnostics));
    expect(r.shape.glsl('sg_def_gyroidBall', [])).toMatch(
      /^float sg_def_gyroidBall\(vec3 p, float scale, float radius, vec3 tint\) \{\n/,
    );
    expect(r.shape.cpu([0.1, 0.2, 0.3], { scale: 6, radius: 0.8, tint: [1, 0, 0] }, [])).toBeCloseTo(
      gyroidBall([0.1, 0.2, 0.3]),
      12,
    );
    expect(r.shape.lipschitz({})).toBe(1.5);
    expect(r.shape.bounds({})).toEqual({ center: [0, 0, 0], radius: 0.8 });
  });

  it('compiles a scene with custom instances to GLSL that glslangValidator accepts for WebGL 1 and 2', () => {
    for (const target of ['webgl1', 'webgl2'] as const) {
      const r = compileGraph(scene(), { target });
      expect(r.ok, JSON.stringify(r.diagnostics)).toBe(true);
      expect(
        r.code.match(/^float sg_def_gyroidBall\w*\(vec3 p, float scale, float radius, vec3 tint\) \{$/gm),
      ).toHaveLength(1);
      expect(glslangErrors(r.code), target).toBeNull();
    }
  });

  it('evaluates custom instances on the CPU: the gyroid ball and the shell around a shape input', () => {
    const ev = createEvaluator(scene());
    if (!ev.ok) throw new Error('compile failed');
    for (const p of [
      [0.1, 0.2, 0.3],
      [0.5, -0.1, 0.2],
      [0, 0.7, 0],
    ] as Vec3[]) {
      const shell = Math.abs(Math.hypot(p[0] - 2, p[1], p[2]) - 0.5) - 0.05;
      expect(ev.value.sample(p).d).toBeCloseTo(Math.min(gyroidBall(p), shell), 6);
    }
    // At x = 2.55 the shell (|0.55 - 0.5| - 0.05 = 0) is the nearest surface.
    expect(ev.value.sample([2.55, 0, 0]).d).toBeCloseTo(0, 6);
  });

  it('a bad body fails the compile with diagnostics at definitions[i].glsl.code and the line', () => {
    const bad = GYROID.replace('float g =', 'float g = gl_FragCoord.x +');
    const r = compileProgram(scene(bad), { target: 'webgl2' }).result;
    expect(r.ok).toBe(false);
    expect(r.diagnostics.filter((d) => d.severity === 'error')).toEqual([
      {
        severity: 'error',
        code: 'custom-glsl',
        path: 'definitions[0].glsl.code',
        definition: 'gyroidBall',
        message:
          'Definition "Gyroid ball", line 3: Built-in variables such as gl_FragCoord are not available in a node body',
      },
    ]);
  });
});
