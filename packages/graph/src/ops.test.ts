import { describe, expect, it } from 'vitest';
import { LIMITS } from './limits.js';
import {
  addNode,
  canConnect,
  clearRenderOptions,
  connect,
  disconnect,
  removeNodes,
  setCamera,
  setLabel,
  setName,
  setParam,
  setRenderOption,
  topologicalOrder,
} from './ops.js';
import { testCatalog } from './testing.js';
import type { SceneDocument } from './types.js';
import { validateGraph } from './validate.js';

const catalog = testCatalog();
const empty = (): SceneDocument => ({
  format: 'sdfgraph',
  version: 1,
  nodes: [{ id: 'out', kind: 'scene.output', params: {}, position: { x: 0, y: 0 } }],
  edges: [],
  output: 'out',
});

function must<T extends { ok: boolean }>(r: T): Extract<T, { ok: true }> {
  if (!r.ok) throw new Error(JSON.stringify(r));
  return r as Extract<T, { ok: true }>;
}

describe('graph operations', () => {
  it('builds a valid graph step by step without mutating inputs', () => {
    const d0 = empty();
    const d1 = must(addNode(d0, catalog, 'sdf.sphere', { x: 1, y: 2 })).doc;
    expect(d0.nodes).toHaveLength(1);
    expect(d1.nodes[1]).toEqual({ id: 'sphere1', kind: 'sdf.sphere', params: { radius: 1 }, position: { x: 1, y: 2 } });
    const d2 = must(addNode(d1, catalog, 'sdf.sphere', { x: 0, y: 0 })).doc;
    expect(d2.nodes[2].id).toBe('sphere2');
    const d3 = must(addNode(d2, catalog, 'op.union', { x: 0, y: 0 })).doc;
    let d = must(connect(d3, catalog, { node: 'sphere1', port: 'out' }, { node: 'union1', port: 'a' })).doc;
    d = must(connect(d, catalog, { node: 'sphere2', port: 'out' }, { node: 'union1', port: 'b' })).doc;
    d = must(connect(d, catalog, { node: 'union1', port: 'out' }, { node: 'out', port: 'shape' })).doc;
    expect(validateGraph(d, catalog).ok).toBe(true);
    expect(topologicalOrder(d).indexOf('union1')).toBeGreaterThan(topologicalOrder(d).indexOf('sphere2'));
    expect(topologicalOrder(d).at(-1)).toBe('out');
  });

  it('refuses wrong types and cycles with a reason, and replaces a taken input', () => {
    let d = must(addNode(empty(), catalog, 'value.number', { x: 0, y: 0 })).doc;
    d = must(addNode(d, catalog, 'op.union', { x: 0, y: 0 })).doc;
    d = must(addNode(d, catalog, 'op.union', { x: 0, y: 0 })).doc;
    d = must(addNode(d, catalog, 'sdf.sphere', { x: 0, y: 0 })).doc;
    d = must(addNode(d, catalog, 'sdf.sphere', { x: 0, y: 0 })).doc;
    expect(canConnect(d, catalog, { node: 'number1', port: 'out' }, { node: 'union1', port: 'a' })).toBe(
      'Number outputs float, but input "a" of Union takes sdf.',
    );
    expect(canConnect(d, catalog, { node: 'number1', port: 'out' }, { node: 'sphere1', port: 'radius' })).toBeNull();
    d = must(connect(d, catalog, { node: 'union1', port: 'out' }, { node: 'union2', port: 'a' })).doc;
    expect(connect(d, catalog, { node: 'union2', port: 'out' }, { node: 'union1', port: 'a' })).toEqual({
      ok: false,
      reason: 'That connection would make a cycle.',
    });
    d = must(connect(d, catalog, { node: 'sphere1', port: 'out' }, { node: 'union1', port: 'b' })).doc;
    d = must(connect(d, catalog, { node: 'sphere2', port: 'out' }, { node: 'union1', port: 'b' })).doc;
    expect(d.edges.filter((e) => e.to.node === 'union1' && e.to.port === 'b').map((e) => e.from.node)).toEqual([
      'sphere2',
    ]);
    d = must(disconnect(d, d.edges[0])).doc;
    expect(d.edges).toHaveLength(1);
  });

  it('variadic inputs take many edges in order', () => {
    let d = must(addNode(empty(), catalog, 'op.unionN', { x: 0, y: 0 })).doc;
    for (let i = 0; i < 3; i++) d = must(addNode(d, catalog, 'sdf.sphere', { x: 0, y: 0 })).doc;
    for (const id of ['sphere3', 'sphere1', 'sphere2'])
      d = must(connect(d, catalog, { node: id, port: 'out' }, { node: 'unionN1', port: 'shapes' })).doc;
    expect(d.edges.map((e) => e.from.node)).toEqual(['sphere3', 'sphere1', 'sphere2']);
  });

  it('setParam checks the spec; removeNodes drops edges and keeps the output', () => {
    const d = must(addNode(empty(), catalog, 'sdf.sphere', { x: 0, y: 0 })).doc;
    expect(setParam(d, catalog, 'sphere1', 'radius', 1000)).toEqual({
      ok: false,
      reason: 'radius must be between 0.001 and 100 (got 1000).',
    });
    expect(must(setParam(d, catalog, 'sphere1', 'radius', 2)).doc.nodes[1].params.radius).toBe(2);
    const c = must(connect(d, catalog, { node: 'sphere1', port: 'out' }, { node: 'out', port: 'shape' })).doc;
    const r = must(removeNodes(c, ['sphere1', 'out'])).doc;
    expect(r.nodes.map((n) => n.id)).toEqual(['out']);
    expect(r.edges).toEqual([]);
  });

  it("labels and names are cut at the format's limits; empty text removes them", () => {
    const doc = empty();
    const labelled = must(setLabel(doc, 'out', 'é'.repeat(LIMITS.labelLength + 1))).doc;
    expect(labelled.nodes[0].label).toBe('é'.repeat(LIMITS.labelLength));
    expect(doc.nodes[0].label).toBeUndefined();
    expect('label' in must(setLabel(labelled, 'out', '')).doc.nodes[0]).toBe(false);
    expect(setLabel(doc, 'missing', 'x')).toEqual({ ok: false, reason: 'No node "missing".' });
    const named = setName(doc, 'n'.repeat(LIMITS.nameLength + 7));
    expect(named.name).toHaveLength(LIMITS.nameLength);
    expect('name' in setName(named, '')).toBe(false);
    expect(validateGraph(named, catalog).ok).toBe(true);
  });

  it('sets and removes the camera and render options without touching the input', () => {
    const doc = empty();
    const camera = { eye: [1, 2, 3] as [number, number, number], target: [0, 0, 0] as [number, number, number] };
    const viewed = setCamera(doc, camera);
    expect(viewed.camera).toEqual(camera);
    expect('camera' in setCamera(viewed, undefined)).toBe(false);
    const rendered = setRenderOption(setRenderOption(doc, 'maxSteps', 64), 'shadows', false);
    expect(rendered.render).toEqual({ maxSteps: 64, shadows: false });
    expect('render' in clearRenderOptions(rendered)).toBe(false);
    expect(doc).toEqual(empty());
  });
});

describe('removeNodes and animation', () => {
  it('drops the tracks of removed nodes and keeps the others', () => {
    const doc: SceneDocument = {
      format: 'sdfgraph',
      version: 2,
      nodes: [
        { id: 's', kind: 'sdf.sphere', params: { radius: 1 }, position: { x: 0, y: 0 } },
        { id: 'out', kind: 'scene.output', params: {}, position: { x: 0, y: 0 } },
      ],
      edges: [{ from: { node: 's', port: 'out' }, to: { node: 'out', port: 'shape' } }],
      output: 'out',
      camera: { eye: [0, 0, 5], target: [0, 0, 0] },
      animation: {
        duration: 2,
        tracks: [
          { target: { node: 's', param: 'radius' }, keys: [{ t: 0, value: 1 }] },
          { target: { camera: 'fov' }, keys: [{ t: 0, value: 40 }] },
        ],
      },
    };
    const r = removeNodes(doc, ['s']);
    expect(r.ok && r.doc.animation?.tracks.map((t) => t.target)).toEqual([{ camera: 'fov' }]);
  });
});
