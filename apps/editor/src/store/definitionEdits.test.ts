import { describe, expect, it } from 'vitest';
import { CATALOG } from '@sdfgraph/compiler';
import { validateGraph, type GraphDefinition, type SceneDocument } from '@sdfgraph/graph';
import { blobScene } from './testScenes';
import { definitionUses, setDefinitionParams, setDefinitionShapes } from './definitionEdits';

const def = (doc: SceneDocument) => doc.definitions![0] as GraphDefinition;

describe('definition head edits', () => {
  it('renames a param everywhere: instances keep their values, the Param node follows', () => {
    const r = setDefinitionParams(
      blobScene(),
      'blob',
      [{ name: 'radius', type: 'float', default: 0.5, min: 0, max: 2 }],
      {
        size: 'radius',
      },
    );
    if (!r.ok) throw new Error(r.reason);
    expect(r.doc.nodes.filter((n) => n.kind === 'def.blob').map((n) => n.params)).toEqual([
      { radius: 0.5 },
      { radius: 0.8 },
    ]);
    expect(def(r.doc).graph.nodes[0].params).toEqual({ name: 'radius' });
    expect(validateGraph(r.doc, CATALOG).ok).toBe(true);
  });

  it('narrows a range (values clamped) and removes a param with the Param nodes reading it', () => {
    const narrowed = setDefinitionParams(blobScene(), 'blob', [
      { name: 'size', type: 'float', default: 0.5, min: 0, max: 0.6 },
    ]);
    expect(narrowed.ok && narrowed.doc.nodes.filter((n) => n.kind === 'def.blob').map((n) => n.params.size)).toEqual([
      0.5, 0.6,
    ]);
    const removed = setDefinitionParams(blobScene(), 'blob', []);
    if (!removed.ok) throw new Error(removed.reason);
    expect(def(removed.doc).graph.nodes.map((n) => n.id)).toEqual(['sphere1', 'defOut']);
    expect(def(removed.doc).graph.edges).toHaveLength(1);
    expect(removed.doc.nodes.find((n) => n.id === 'blob1')!.params).toEqual({});
    expect(validateGraph(removed.doc, CATALOG).ok).toBe(true);
  });

  it('adds a shape input, and says where a definition is used', () => {
    const r = setDefinitionShapes(blobScene(), 'blob', ['base']);
    expect(r.ok && def(r.doc).shapes).toEqual(['base']);
    expect(definitionUses(blobScene(), 'blob')).toEqual({ scene: ['blob1', 'blob2'], definitions: [] });
  });
});
