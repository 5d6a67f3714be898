import { describe, expect, it } from 'vitest';
import { parseDocument, serializeDocument } from '../format.js';
import { testCatalog } from '../testing.js';
import type { SceneDocument } from '../types.js';
import { validateGraph } from '../validate.js';
import {
  addDefinition,
  inlineInstance,
  instancesOf,
  removeDefinition,
  renameDefinition,
  updateDefinition,
} from './edit.js';
import { blobDefinition, blobScene, node, usingDefinition } from './testing.js';

const catalog = testCatalog();
const reason = (r: { ok: boolean; reason?: string }) => (r.ok ? '' : r.reason);
const docOf = (r: { ok: true; doc: SceneDocument } | { ok: false; reason: string }): SceneDocument => {
  if (!r.ok) throw new Error(r.reason);
  return r.doc;
};

/** blobScene plus definition "wrap" holding one blob instance, and an instance of wrap in the scene. */
function nested(): SceneDocument {
  const wrap = usingDefinition('wrap', ['blob']);
  wrap.graph.nodes[0].params = { radius: 0.5 };
  const doc = blobScene([blobDefinition(), wrap]);
  doc.nodes.push(node('w', 'def.wrap'));
  return doc;
}

describe('definition edits', () => {
  it('adds a definition, refusing taken and reserved ids', () => {
    const doc = docOf(addDefinition(blobScene(), usingDefinition('ring', [])));
    expect(doc.definitions!.map((d) => d.id)).toEqual(['blob', 'ring']);
    expect(reason(addDefinition(doc, usingDefinition('ring', [])))).toBe('A definition with id "ring" already exists.');
    expect(reason(addDefinition(doc, usingDefinition('param', [])))).toBe(
      '"param" cannot name a definition: "def.param" is a built-in kind of definition graphs.',
    );
  });

  it('renames a definition and every instance kind, in the scene and inside other definitions', () => {
    const doc = docOf(renameDefinition(nested(), 'blob', 'ball'));
    expect(doc.definitions!.map((d) => d.id)).toEqual(['ball', 'wrap']);
    expect(doc.nodes[2].kind).toBe('def.ball');
    expect(doc.definitions![1].graph!.nodes[0].kind).toBe('def.ball');
    expect(validateGraph(doc, catalog)).toMatchObject({ ok: true });
    expect(reason(renameDefinition(doc, 'ball', 'wrap'))).toBe('A definition with id "wrap" already exists.');
  });

  it('refuses to remove a definition while it is used, naming where', () => {
    const doc = nested();
    expect(instancesOf(doc, 'blob')).toEqual([{ node: 'b1' }, { node: 'i0', definition: 'wrap' }]);
    expect(reason(removeDefinition(doc, 'blob'))).toBe(
      'Definition "blob" is still used by node "b1" in the scene, node "i0" in definition "wrap"; delete or inline them first.',
    );
    // Inlining the wrap instance frees "wrap"; its blob instance "i0" now sits in the scene.
    const noWrap = docOf(removeDefinition(docOf(inlineInstance(doc, 'w')), 'wrap'));
    expect(noWrap.definitions!.map((d) => d.id)).toEqual(['blob']);
    expect(instancesOf(noWrap, 'blob')).toEqual([{ node: 'b1' }, { node: 'i0' }]);
    const plain = docOf(inlineInstance(docOf(inlineInstance(noWrap, 'b1')), 'i0'));
    const none = docOf(removeDefinition(plain, 'blob'));
    expect(none.definitions).toBeUndefined();
    expect(validateGraph(none, catalog)).toMatchObject({ ok: true });
  });

  it('brings instances along when a definition changes its params and shapes', () => {
    const doc = blobScene();
    doc.nodes[2].params = { radius: 1.8 };
    const changed = docOf(
      updateDefinition(doc, 'blob', (def) => {
        def.params = [
          { name: 'radius', type: 'float', default: 0.5, min: 0.1, max: 1 },
          { name: 'tint', type: 'color', default: [1, 0, 0] },
        ];
        def.shapes = [];
        def.graph!.nodes.splice(2, 1);
        def.graph!.edges = def.graph!.edges.filter((e) => e.from.node !== 'a');
      }),
    );
    expect(changed.nodes[2].params).toEqual({ radius: 1, tint: [1, 0, 0] });
    // The box fed shape input "a", which went.
    expect(changed.edges.map((e) => `${e.from.node}->${e.to.node}.${e.to.port}`)).toEqual([
      'num->b1.radius',
      'b1->out.shape',
    ]);
    expect(validateGraph(changed, catalog)).toMatchObject({ ok: true });
    expect(reason(updateDefinition(doc, 'blob', (def) => ({ ...def, id: 'other' })))).toBe(
      'Use renameDefinition to change the id of definition "blob".',
    );
  });
});

describe('version 2 files', () => {
  it('round-trip with their definitions byte for byte', () => {
    const doc = nested();
    doc.definitions!.push({
      id: 'gyroid',
      name: 'Gyroid',
      doc: 'A gyroid shell',
      params: [{ name: 'scale', type: 'float', default: 4, min: 0.1, max: 20 }],
      shapes: [],
      glsl: { code: 'float f(vec3 p) {\n  return 0.1;\n}', lipschitz: 1.5, bound: { center: [0, 0, 0], radius: 2 } },
    });
    const text = serializeDocument(doc);
    const r = parseDocument(text, catalog);
    if (!r.ok) throw new Error(r.errors[0].message);
    expect(JSON.stringify(r.value.definitions)).toBe(JSON.stringify(doc.definitions));
    expect(serializeDocument(r.value)).toBe(text);
  });

  it('are what version 1 files become: the same graph at version 2', () => {
    const v1 = { ...blobScene([]), version: 1 };
    delete v1.definitions;
    v1.nodes = v1.nodes.filter((n) => n.kind !== 'def.blob');
    v1.edges = [];
    const r = parseDocument(JSON.stringify(v1), catalog);
    if (!r.ok) throw new Error(r.errors[0].message);
    // (The look step of the migration adds lighting and material defaults: not this test's business.)
    const { nodes, edges, output, version } = r.value;
    expect({ nodes, edges, output, version }).toEqual({
      nodes: v1.nodes,
      edges: v1.edges,
      output: v1.output,
      version: 2,
    });
    expect(JSON.parse(serializeDocument(r.value)).version).toBe(2);
  });
});
