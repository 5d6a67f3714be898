import { describe, expect, it } from 'vitest';
import type { GraphEdge, GraphNode, SceneDocument, Vec3 } from '@sdfgraph/graph';
import { opSmoothUnion } from '../kinds/combine/ops.js';
import { length, sub } from '../math/glslMath.js';
import { createEvaluator } from '../evaluator.js';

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
const doc = (nodes: GraphNode[], edges: GraphEdge[]): SceneDocument => ({
  format: 'sdfgraph',
  version: 1,
  name: 'test',
  nodes,
  edges,
  output: 'out',
});

/** A sphere, then `levels` smooth unions that each take the previous node on both inputs (2^levels paths). */
function doubledChain(levels: number, k: number): SceneDocument {
  const nodes = [node('s', 'sdf.sphere', { radius: 1 })];
  const edges: GraphEdge[] = [];
  let prev = 's';
  for (let i = 0; i < levels; i++) {
    const id = `u${i}`;
    nodes.push(node(id, 'op.smoothUnion', { k }));
    edges.push(edge(prev, id, 'a'), edge(prev, id, 'b'));
    prev = id;
  }
  nodes.push(node('out', 'scene.output'));
  edges.push(edge(prev, 'out', 'shape'));
  return doc(nodes, edges);
}

describe('evaluateIr on shared subtrees', () => {
  it('evaluates a 200-deep chain of smooth unions sharing both inputs once per level', () => {
    const k = 0.01;
    const ev = createEvaluator(doubledChain(200, k));
    if (!ev.ok) throw new Error(JSON.stringify(ev.diagnostics));
    const p: Vec3 = [0.3, 1.7, -0.4];
    const start = performance.now();
    const d = ev.value.distance(p);
    // Before: 2^200 paths, never returned. A generous bound for 2 loaded CI cores.
    expect(performance.now() - start).toBeLessThan(500);
    let direct = length(p) - 1;
    for (let i = 0; i < 200; i++) direct = opSmoothUnion(direct, direct, k);
    expect(d).toBeCloseTo(direct, 5);
    // opSmoothUnion(d, d, k) = d - k/4 (h = 1/2), so 200 levels take off 0.5.
    expect(d).toBeCloseTo(length(p) - 1.5, 5);
    expect(ev.value.primitivesAt(p)).toBe(1);
  });

  it('keeps a shared shape reached through different translations apart', () => {
    const k = 0.1;
    const nodes = [
      node('s', 'sdf.sphere', { radius: 0.5 }),
      node('left', 'domain.translate', { offset: [-1, 0, 0] }),
      node('right', 'domain.translate', { offset: [1, 0, 0] }),
      node('u', 'op.smoothUnion', { k }),
      node('twice', 'op.smoothUnion', { k }),
      node('out', 'scene.output'),
    ];
    const edges = [
      edge('s', 'left', 'shape'),
      edge('s', 'right', 'shape'),
      edge('left', 'u', 'a'),
      edge('right', 'u', 'b'),
      edge('u', 'twice', 'a'),
      edge('u', 'twice', 'b'),
      edge('twice', 'out', 'shape'),
    ];
    const ev = createEvaluator(doc(nodes, edges));
    if (!ev.ok) throw new Error(JSON.stringify(ev.diagnostics));
    for (const p of [
      [-1.2, 0.3, 0],
      [0.9, -0.2, 0.4],
      [0, 0, 0],
    ] as Vec3[]) {
      const a = length(sub(p, [-1, 0, 0])) - 0.5;
      const b = length(sub(p, [1, 0, 0])) - 0.5;
      const once = opSmoothUnion(a, b, k);
      expect(ev.value.distance(p)).toBeCloseTo(opSmoothUnion(once, once, k), 9);
      expect(ev.value.primitivesAt(p)).toBe(2);
    }
  });
});
