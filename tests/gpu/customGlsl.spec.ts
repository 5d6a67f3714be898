import { expect, test } from '@playwright/test';
import { compileGraph, createEvaluator } from '@sdfgraph/compiler';
import type { SceneDocument, Vec3 } from '@sdfgraph/graph';
import { CORPUS } from '../../packages/glsl/src/testing/corpus';
import { agrees, evaluateOnGpu } from '../support/gpuEval';

/**
 * The CPU interpreter of custom GLSL bodies (@sdfgraph/glsl) against the GPU running the printed body:
 * every body of the glsl package's corpus as a definition with a float and a vec3 param and two shape
 * inputs (a sphere and a box), sampled at the same points on both sides.
 */

const at = { x: 0, y: 0 };

function customScene(code: string): SceneDocument {
  return {
    format: 'sdfgraph',
    version: 2,
    definitions: [
      {
        id: 'custom',
        name: 'Custom',
        params: [
          { name: 'radius', type: 'float', default: 0.5, min: 0, max: 2 },
          { name: 'tint', type: 'vec3', default: [0.5, 0.4, 0.3] },
        ],
        shapes: ['a', 'b'],
        glsl: { code },
      },
    ],
    nodes: [
      { id: 'c1', kind: 'def.custom', params: { radius: 0.45, tint: [0.4, 0.3, 0.6] }, position: at },
      { id: 'ball', kind: 'sdf.sphere', params: { radius: 0.7 }, position: at },
      { id: 'box', kind: 'sdf.box', params: { size: [0.3, 0.5, 0.4] }, position: at },
      { id: 'out', kind: 'scene.output', params: {}, position: at },
    ],
    edges: [
      { from: { node: 'ball', port: 'out' }, to: { node: 'c1', port: 'a' } },
      { from: { node: 'box', port: 'out' }, to: { node: 'c1', port: 'b' } },
      { from: { node: 'c1', port: 'out' }, to: { node: 'out', port: 'shape' } },
    ],
    output: 'out',
  };
}

/** Deterministic points in a cube of half-size 2 (a linear congruential generator). */
function points(count: number, seed: number): Vec3[] {
  let s = seed >>> 0 || 1;
  const rnd = () => ((s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 2 ** 32) * 4 - 2;
  return Array.from({ length: count }, () => [rnd(), rnd(), rnd()] as Vec3);
}

test('custom GLSL bodies: the CPU interpreter agrees with the GPU (Chromium WebGL2, float32)', async ({ page }) => {
  const names = Object.keys(CORPUS);
  const cases = names.map((name, i) => {
    const doc = customScene(CORPUS[name]!);
    const r = compileGraph(doc, { target: 'snippet' });
    if (!r.ok) throw new Error(`${name}: ${JSON.stringify(r.diagnostics)}`);
    const ev = createEvaluator(doc, 0);
    if (!ev.ok) throw new Error(`${name}: evaluator failed`);
    const pts = points(64, 91 + i);
    const packed = r.packUniforms(doc, 0);
    return {
      cpu: pts.map((p) => ev.value.sample(p).d),
      gpu: {
        name,
        sceneCode: r.sceneCode,
        params: [...packed.params],
        bounds: [...packed.bounds],
        paramVec4Count: r.paramVec4Count,
        boundVec4Count: r.boundVec4Count,
        time: 0,
        points: pts,
      },
    };
  });
  const results = await evaluateOnGpu(
    page,
    cases.map((c) => c.gpu),
  );
  const problems: string[] = [];
  results.forEach((res, i) => {
    if ('error' in res) return problems.push(`${res.name}: GPU compile failed: ${res.error}`);
    res.values.forEach((g, j) => {
      const cpu = cases[i]!.cpu[j]!;
      if (!agrees(g[0]!, cpu)) problems.push(`${res.name} at ${cases[i]!.gpu.points[j]}: GPU ${g[0]} vs CPU ${cpu}`);
    });
  });
  expect(problems.slice(0, 20)).toEqual([]);
  expect(results).toHaveLength(names.length);
});
