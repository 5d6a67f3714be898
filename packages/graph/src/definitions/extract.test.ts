import { describe, expect, it } from 'vitest';
import { testCatalog } from '../testing.js';
import type { SceneDocument } from '../types.js';
import { validateGraph } from '../validate.js';
import { expandInstances } from './expand.js';
import { extractDefinition } from './extract.js';
import { edge, node } from './testing.js';

const catalog = testCatalog();

/** A sphere (radius driven by a Number) united with a box, feeding the output. */
function plain(): SceneDocument {
  return {
    format: 'sdfgraph',
    version: 2,
    nodes: [
      node('box', 'sdf.box', { size: [1, 2, 1] }),
      node('num', 'value.number', { value: 0.7 }),
      node('s', 'sdf.sphere', { radius: 1.5 }),
      node('u', 'op.union'),
      node('out', 'scene.output'),
    ],
    edges: [edge('num', 's', 'radius'), edge('s', 'u', 'a'), edge('box', 'u', 'b'), edge('u', 'out', 'shape')],
    output: 'out',
  };
}

/** Nodes and edges as sets of text, ids with `prefix` taken off, so documents can be compared up to renaming. */
function shape(doc: SceneDocument, prefix = ''): { nodes: string[]; edges: string[] } {
  const id = (s: string) => (s.startsWith(prefix) ? s.slice(prefix.length) : s);
  return {
    nodes: doc.nodes.map((n) => `${id(n.id)} ${n.kind} ${JSON.stringify(n.params)}`).sort(),
    edges: doc.edges.map((e) => `${id(e.from.node)}.${e.from.port} -> ${id(e.to.node)}.${e.to.port}`).sort(),
  };
}

describe('extractDefinition', () => {
  it('replaces the selection by one instance whose inputs are the edges coming in', () => {
    const r = extractDefinition(plain(), ['s', 'u'], { id: 'blob', name: 'Blob' }, catalog);
    if (!r.ok) throw new Error(r.reason);
    expect(r).toMatchObject({ definitionId: 'blob', instanceId: 'blob1' });
    expect(r.doc.nodes.map((n) => `${n.id}:${n.kind}`)).toEqual([
      'box:sdf.box',
      'num:value.number',
      'blob1:def.blob',
      'out:scene.output',
    ]);
    expect(r.doc.nodes[2].params).toEqual({ radius: 1.5 });
    expect(r.doc.edges.map((e) => `${e.from.node}->${e.to.node}.${e.to.port}`)).toEqual([
      'blob1->out.shape',
      'num->blob1.radius',
      'box->blob1.b',
    ]);
    const def = r.doc.definitions![0];
    expect(def.params).toEqual([{ name: 'radius', type: 'float', default: 1.5, min: 0.001, max: 100 }]);
    expect(def.shapes).toEqual(['b']);
    expect(def.graph!.nodes.map((n) => `${n.id}:${n.kind}:${JSON.stringify(n.params)}`)).toEqual([
      's:sdf.sphere:{"radius":1.5}',
      'u:op.union:{}',
      'param_radius:def.param:{"name":"radius"}',
      'shape_b:def.shape:{"name":"b"}',
      'output:def.output:{}',
    ]);
    expect(validateGraph(r.doc, catalog)).toMatchObject({ ok: true });
  });

  it('expanding the extracted document gives back the original nodes and edges', () => {
    const original = plain();
    const r = extractDefinition(original, ['s', 'u'], { id: 'blob', name: 'Blob' }, catalog);
    if (!r.ok) throw new Error(r.reason);
    expect(shape(expandInstances(r.doc, catalog), 'blob1_')).toEqual(shape(original));
    // With an exposed param instead of a driving edge, the value goes back into the param.
    const undriven = { ...plain(), edges: plain().edges.slice(1) };
    const x = extractDefinition(
      undriven,
      ['s', 'u'],
      { id: 'blob', name: 'Blob', exposed: [{ node: 's', param: 'radius', name: 'size' }] },
      catalog,
    );
    if (!x.ok) throw new Error(x.reason);
    expect(x.doc.definitions![0].params).toEqual([{ name: 'size', type: 'float', default: 1.5, min: 0.001, max: 100 }]);
    expect(shape(expandInstances(x.doc, catalog), 'blob1_')).toEqual(shape(undriven));
  });

  it('exposes animated params, so their tracks move to the instance', () => {
    const doc = { ...plain(), edges: plain().edges.slice(1) };
    doc.animation = { duration: 1, tracks: [{ target: { node: 's', param: 'radius' }, keys: [{ t: 0, value: 1 }] }] };
    const r = extractDefinition(doc, ['s', 'u'], { id: 'blob', name: 'Blob' }, catalog);
    if (!r.ok) throw new Error(r.reason);
    expect(r.doc.animation!.tracks[0].target).toEqual({ node: 'blob1', param: 'radius' });
    expect(validateGraph(r.doc, catalog)).toMatchObject({ ok: true });
  });

  it('refuses selections without exactly one shape leaving them, and bad names', () => {
    const reason = (ids: string[], id = 'blob', exposed: { node: string; param: string; name: string }[] = []) => {
      const r = extractDefinition(plain(), ids, { id, name: 'Blob', exposed }, catalog);
      return r.ok ? '' : r.reason;
    };
    expect(reason(['box', 's'])).toBe(
      'A definition has exactly one shape output, but "s" (sdf), "box" (sdf) leave the selection. Select the nodes that make one shape.',
    );
    expect(reason(['num'])).toBe(
      'A definition has exactly one shape output, but "num" (float) leaves the selection. Select the nodes that make one shape.',
    );
    expect(reason([])).toBe('Select the nodes to make a definition from.');
    expect(reason(['u', 'out'])).toBe('The Scene Output node cannot go into a definition.');
    expect(reason(['s', 'u'], 'a-b')).toBe(
      '"a-b" is not a valid definition id: it must start with a letter and hold only letters, digits and "_".',
    );
    expect(reason(['s', 'u'], 'blob', [{ node: 's', param: 'radius', name: 'r' }])).toBe(
      'Param "radius" of node "s" is driven by an edge, so it cannot be exposed as well.',
    );
    expect(reason(['s', 'u'], 'blob', [{ node: 'u', param: 'radius', name: 'r' }])).toBe(
      'Node "u" in the selection has no param "radius" to expose.',
    );
  });
});
