import { describe, expect, it } from 'vitest';
import type { GraphEdge, GraphNode, SceneDocument } from '@sdfgraph/graph';
import { compileGraph } from '../../compile.js';
import { createEvaluator } from '../../evaluator.js';
import { glslangErrors, wrapScene } from '../../../testing/glslang.js';

const node = (id: string, kind: string, params: GraphNode['params'] = {}): GraphNode => ({
  id,
  kind,
  params,
  position: { x: 0, y: 0 },
});
const edge = (from: string, to: string, port: string): GraphEdge => ({
  from: { node: from, port: 'out' },
  to: { node: to, port },
});

/** Two spheres, a rough matte red one and a smooth glowing metal one, smooth-unioned with k = 1. */
function blended(rough = 0.9): SceneDocument {
  return {
    format: 'sdfgraph',
    version: 2,
    nodes: [
      node('a', 'sdf.sphere', { radius: 0.5 }),
      node('ta', 'domain.translate', { offset: [-1, 0, 0] }),
      node('ma', 'mat.material', {
        color: [1, 0, 0],
        reflectivity: 0,
        roughness: rough,
        metalness: 0,
        emission: [0, 0, 0],
        emissionStrength: 0,
      }),
      node('b', 'sdf.sphere', { radius: 0.5 }),
      node('tb', 'domain.translate', { offset: [1, 0, 0] }),
      node('mb', 'mat.material', {
        color: [0, 0, 1],
        reflectivity: 1,
        roughness: 0.1,
        metalness: 1,
        emission: [1, 0.5, 0],
        emissionStrength: 4,
      }),
      node('u', 'op.smoothUnion', { k: 1 }),
      node('out', 'scene.output'),
    ],
    edges: [
      edge('a', 'ta', 'shape'),
      edge('ta', 'ma', 'shape'),
      edge('b', 'tb', 'shape'),
      edge('tb', 'mb', 'shape'),
      edge('ma', 'u', 'a'),
      edge('mb', 'u', 'b'),
      edge('u', 'out', 'shape'),
    ],
    output: 'out',
  };
}

describe('mat.material', () => {
  it('carries roughness, metalness and emission times strength, blended through a smooth union as colours are', () => {
    const ev = createEvaluator(blended());
    if (!ev.ok) throw new Error(ev.diagnostics[0].message);
    expect(ev.value.sample([-1.6, 0, 0]).material).toEqual([1, 0, 0, 0, 0.9, 0, 0, 0, 0]);
    expect(ev.value.sample([1.6, 0, 0]).material).toEqual([0, 0, 1, 1, 0.1, 1, 4, 2, 0]);
    // Halfway the two spheres are equally near: every field is the mean of the two.
    const mid = ev.value.sample([0, 0, 0]).material;
    [0.5, 0, 0.5, 0.5, 0.5, 0.5, 2, 1, 0].forEach((v, i) => expect(mid[i]).toBeCloseTo(v, 6));
  });

  it('keeps its params as uniforms: a new roughness or emission changes values, never the shader text', () => {
    const a = compileGraph(blended(0.9), { target: 'webgl2' });
    const b = compileGraph(blended(0.3), { target: 'webgl2' });
    expect(a.ok && b.ok).toBe(true);
    expect(b.sceneCode).toBe(a.sceneCode);
    expect(b.packUniforms(blended(0.3), 0).params).not.toEqual(a.packUniforms(blended(0.9), 0).params);
    expect(a.sceneCode).toContain('SgMaterial sceneMaterial(vec3 p) {');
    expect(a.sceneCode).toContain('sg_mixMaterial(');
    expect(glslangErrors(wrapScene(a.sceneCode, '100'))).toBeNull();
    expect(glslangErrors(wrapScene(a.sceneCode, '300'))).toBeNull();
  });
});
