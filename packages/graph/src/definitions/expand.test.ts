import { describe, expect, it } from 'vitest';
import { testCatalog } from '../testing.js';
import type { SceneDocument } from '../types.js';
import { validateGraph } from '../validate.js';
import { expandInstances, tryExpandInstances } from './expand.js';
import { inlineInstance } from './edit.js';
import { blobDefinition, blobScene, edge, node, usingDefinition } from './testing.js';
import type { Definition } from './types.js';

const catalog = testCatalog();
const edgesOf = (doc: SceneDocument) => doc.edges.map((e) => `${e.from.node}->${e.to.node}.${e.to.port}`);

describe('expandInstances', () => {
  it('replaces an instance by its nodes: shape input from the feeding edge, a driven param from its edge', () => {
    const twin = expandInstances(blobScene(), catalog);
    expect(twin.definitions).toBeUndefined();
    expect(twin.nodes.map((n) => `${n.id}:${n.kind}`)).toEqual([
      'box:sdf.box',
      'num:value.number',
      'b1_s:sdf.sphere',
      'b1_u:op.union',
      'out:scene.output',
    ]);
    expect(edgesOf(twin)).toEqual(['b1_u->out.shape', 'num->b1_s.radius', 'b1_s->b1_u.a', 'box->b1_u.b']);
    expect(validateGraph(twin, catalog).ok).toBe(true);
  });

  it("writes an undriven param's value into the param it fed, and moves animation tracks there", () => {
    const doc = blobScene();
    doc.edges = doc.edges.filter((e) => e.from.node !== 'num');
    doc.nodes[2].params = { radius: 1.25 };
    doc.animation = {
      duration: 2,
      tracks: [
        {
          target: { node: 'b1', param: 'radius' },
          keys: [
            { t: 0, value: 0.5 },
            { t: 2, value: 1 },
          ],
        },
      ],
    };
    const twin = expandInstances(doc, catalog);
    expect(twin.nodes.find((n) => n.id === 'b1_s')!.params).toEqual({ radius: 1.25 });
    expect(edgesOf(twin)).toEqual(['b1_u->out.shape', 'b1_s->b1_u.a', 'box->b1_u.b']);
    expect(twin.animation!.tracks.map((t) => t.target)).toEqual([{ node: 'b1_s', param: 'radius' }]);
    expect(validateGraph(twin, catalog).ok).toBe(true);
  });

  it('expands nested instances with nested prefixes, and keeps ids unique', () => {
    const wrap = usingDefinition('wrap', ['blob', 'blob']);
    for (const n of wrap.graph.nodes) if (n.kind === 'def.blob') n.params = { radius: 0.5 };
    const doc = blobScene([blobDefinition(), wrap]);
    // A node already called like a copy forces the next free suffix.
    doc.nodes.push(node('w_i0_s', 'sdf.sphere', { radius: 1 }), node('w', 'def.wrap'), node('all', 'op.unionN'));
    doc.edges = [
      edge('box', 'b1', 'a'),
      edge('b1', 'all', 'shapes'),
      edge('w', 'all', 'shapes'),
      edge('w_i0_s', 'all', 'shapes'),
      edge('all', 'out', 'shape'),
    ];
    expect(validateGraph(doc, catalog)).toMatchObject({ ok: true });
    const twin = expandInstances(doc, catalog);
    expect(twin.nodes.map((n) => n.id)).toEqual([
      'box',
      'num',
      'b1_s',
      'b1_u',
      'out',
      'w_i0_s',
      'w_i0_s_2',
      'w_i0_u',
      'w_i1_s',
      'w_i1_u',
      'w_n',
      'all',
    ]);
    // Inside "wrap" nothing feeds the blobs' shape inputs, so their unions get only the sphere.
    expect(edgesOf(twin)).toEqual([
      'b1_u->all.shapes',
      'w_n->all.shapes',
      'w_i0_s->all.shapes',
      'all->out.shape',
      'b1_s->b1_u.a',
      'box->b1_u.b',
      'w_i0_u->w_n.shapes',
      'w_i1_u->w_n.shapes',
      'w_i0_s_2->w_i0_u.a',
      'w_i1_s->w_i1_u.a',
    ]);
    expect(twin.nodes.find((n) => n.id === 'w_i0_s_2')!.params).toEqual({ radius: 0.5 });
    expect(validateGraph(twin, catalog).ok).toBe(true);
  });

  it('refuses GLSL definitions and cycles with a message', () => {
    const glsl: Definition = {
      id: 'g',
      name: 'G',
      params: [],
      shapes: [],
      glsl: { code: 'float f(vec3 p) { return 1.0; }' },
    };
    const doc = blobScene([blobDefinition(), glsl]);
    expect(expandInstances(doc, catalog).nodes).toHaveLength(5); // unused: dropped with the definitions block
    doc.nodes[2] = node('b1', 'def.g');
    expect(tryExpandInstances(doc, catalog)).toEqual({
      ok: false,
      reason:
        'Cannot expand the scene: it holds an instance of "g", a GLSL definition, whose code has no nodes to copy.',
    });
    const loop = blobScene([blobDefinition(), usingDefinition('a', ['a'])]);
    expect(() => expandInstances(loop, catalog)).toThrow(
      'Cannot expand the scene\'s instances: Definition "a" uses itself: a -> a.',
    );
  });
});

describe('inlineInstance', () => {
  it('turns one instance back into nodes, keeping inner ids that are free', () => {
    const doc = blobScene();
    doc.nodes.push(node('s', 'sdf.sphere', { radius: 2 }));
    const r = inlineInstance(doc, 'b1');
    if (!r.ok) throw new Error(r.reason);
    expect(r.doc.nodes.map((n) => n.id)).toEqual(['box', 'num', 'b1_s', 'u', 'out', 's']);
    expect(edgesOf(r.doc)).toEqual(['u->out.shape', 'num->b1_s.radius', 'b1_s->u.a', 'box->u.b']);
    expect(r.doc.definitions).toEqual([blobDefinition()]);
    expect(inlineInstance(doc, 'box')).toEqual({ ok: false, reason: 'Node "box" is not an instance of a definition.' });
    expect(inlineInstance(doc, 'zz')).toEqual({ ok: false, reason: 'There is no node "zz".' });
  });
});
