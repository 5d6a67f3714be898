import { describe, expect, it } from 'vitest';
import type { SceneDocument } from '@sdfgraph/graph';
import { compileGraph } from '../compile.js';

const node = (id: string, kind: string, params: Record<string, unknown> = {}) => ({
  id,
  kind,
  params,
  position: { x: 0, y: 0 },
});
const edge = (from: string, to: string, port: string) => ({
  from: { node: from, port: 'out' },
  to: { node: to, port },
});

function scene(withPlane: boolean): SceneDocument {
  return {
    format: 'sdfgraph',
    version: 1,
    nodes: [
      node('sphere1', 'sdf.sphere', { radius: 1 }),
      node('plane1', 'sdf.plane', { normal: [0, 0.5, 0], offset: -0.8 }),
      node('union1', 'op.union'),
      node('output', 'scene.output'),
    ],
    edges: [
      edge('sphere1', 'union1', 'a'),
      ...(withPlane ? [edge('plane1', 'union1', 'b')] : []),
      edge('union1', 'output', 'shape'),
    ],
    output: 'output',
  } as SceneDocument;
}

describe('groundPlane', () => {
  it('gives the split-off plane with the current values, its normal made unit', () => {
    const doc = scene(true);
    const r = compileGraph(doc);
    expect(r.diagnostics).toEqual([]);
    expect(r.groundPlane?.(doc, 0)).toEqual({ normal: [0, 1, 0], offset: -0.8 });
    // A param change (no recompile) moves it.
    const moved = {
      ...doc,
      nodes: doc.nodes.map((n) => (n.id === 'plane1' ? { ...n, params: { ...n.params, offset: 0.25 } } : n)),
    };
    expect(r.groundPlane?.(moved, 0)?.offset).toBe(0.25);
  });
  it('is null when no plane is split off', () => {
    const doc = scene(false);
    const r = compileGraph(doc);
    expect(r.ok).toBe(true);
    expect(r.groundPlane?.(doc, 0)).toBeNull();
  });
});
