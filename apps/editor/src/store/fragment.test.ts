import { describe, expect, it } from 'vitest';
import { CATALOG } from '@sdfgraph/compiler';
import { defaultScene } from '../defaultScene';
import { extractFragment, insertFragment, parseFragment } from './fragment';
import { freshId } from '@sdfgraph/graph';
import { emptyScene } from '../defaultScene';
import { sphereFragment } from './testScenes';

describe('fragments (clipboard and groups)', () => {
  it('round-trips through JSON text', () => {
    const frag = extractFragment(defaultScene(CATALOG), ['box1', 'translate1']);
    expect(parseFragment(JSON.stringify(frag))).toEqual(frag);
  });

  it('accepts a whole scene file but never its output node', () => {
    const frag = parseFragment(JSON.stringify(defaultScene(CATALOG)))!;
    expect(frag.nodes.some((n) => n.kind === 'scene.output')).toBe(false);
    expect(frag.edges.every((e) => e.to.node !== 'output')).toBe(true);
  });

  it('rejects text that is not a graph', () => {
    expect(parseFragment('hello')).toBeNull();
    expect(parseFragment('{"format":"other","nodes":[],"edges":[]}')).toBeNull();
    expect(parseFragment('{"format":"sdfgraph-fragment","nodes":{}}')).toBeNull();
  });

  it('validates pasted nodes against the catalog', () => {
    const doc = defaultScene(CATALOG);
    const hostile = {
      format: 'sdfgraph-fragment' as const,
      version: 1 as const,
      nodes: [{ id: 'x', kind: 'sdf.sphere', params: { radius: 1e9 }, position: { x: 0, y: 0 } }],
      edges: [],
    };
    expect(insertFragment(doc, CATALOG, hostile, { x: 0, y: 0 })).toMatch(/not valid/);
    const labelled = {
      ...hostile,
      nodes: [{ ...hostile.nodes[0], params: { radius: 1 }, label: '<script>alert(1)</script>' }],
    };
    const ok = insertFragment(doc, CATALOG, labelled, { x: 0, y: 0 });
    expect(typeof ok).toBe('object');
  });

  // Issue 17, item 3: a 20,000-node paste took 41 s before it was refused (ids and copies per node).
  it('refuses a paste over the node limit at once, saying how many', () => {
    const doc = defaultScene(CATALOG);
    const start = performance.now();
    const r = insertFragment(doc, CATALOG, sphereFragment(20_000), { x: 0, y: 0 });
    // A bound for a blow-up, not a benchmark: the old code took tens of seconds here.
    expect(performance.now() - start).toBeLessThan(1000);
    expect(r).toBe(
      `The paste was refused: it holds 20,000 nodes, and with the scene's ${doc.nodes.length} that makes ` +
        `${(20_000 + doc.nodes.length).toLocaleString('en')}; a scene holds at most 5,000.`,
    );
  });

  it('inserts thousands of nodes in linear time, with the ids freshId would give', () => {
    const doc = emptyScene();
    const start = performance.now();
    const r = insertFragment(doc, CATALOG, sphereFragment(4_999), { x: 10, y: 0 });
    expect(performance.now() - start).toBeLessThan(3000);
    if (typeof r === 'string') throw new Error(r);
    expect(r.doc.nodes).toHaveLength(5_000);
    const ids = [...r.ids.values()];
    expect(ids.slice(0, 3)).toEqual(['sphere1', 'sphere2', 'sphere3']);
    expect(ids[4_998]).toBe('sphere4999');
    expect(new Set(ids).size).toBe(4_999);
    // Same ids one at a time: the lowest free number, around ids already taken.
    const taken = {
      ...doc,
      nodes: [...doc.nodes, { id: 'sphere2', kind: 'sdf.sphere', params: { radius: 1 }, position: { x: 0, y: 0 } }],
    };
    const r2 = insertFragment(taken, CATALOG, sphereFragment(3), { x: 0, y: 0 });
    expect(typeof r2 === 'object' && [...r2.ids.values()]).toEqual(['sphere1', 'sphere3', 'sphere4']);
    expect(freshId(taken, 'sdf.sphere')).toBe('sphere1');
  });
});
