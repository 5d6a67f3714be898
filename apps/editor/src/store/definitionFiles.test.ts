import { describe, expect, it } from 'vitest';
import { CATALOG } from '@sdfgraph/compiler';
import { definitionKind, type GraphDefinition, type SceneDocument } from '@sdfgraph/graph';
import { blobScene } from './testScenes';
import { bundleOf, definitionFileText, freshDefinitionId, mergeBundle, parseDefinitionFile } from './definitionFiles';
import { parseSaved, serializeForSave } from './savedText';
import { decodeShareHash, encodeShareHash } from './share';
import { emptyScene } from '../defaultScene';

/** blobScene plus a definition "pair" that holds two blobs (so "pair" depends on "blob"). */
function pairScene(): SceneDocument {
  const doc = blobScene();
  const pair: GraphDefinition = {
    id: 'pair',
    name: 'Pair',
    params: [],
    shapes: [],
    graph: {
      nodes: [
        { id: 'b1', kind: 'def.blob', params: { size: 0.3 }, position: { x: 0, y: 0 } },
        { id: 'b2', kind: 'def.blob', params: { size: 0.6 }, position: { x: 0, y: 100 } },
        { id: 'u', kind: 'op.union', params: {}, position: { x: 200, y: 0 } },
        { id: 'out', kind: 'def.output', params: {}, position: { x: 400, y: 0 } },
      ],
      edges: [
        { from: { node: 'b1', port: 'out' }, to: { node: 'u', port: 'a' } },
        { from: { node: 'b2', port: 'out' }, to: { node: 'u', port: 'b' } },
        { from: { node: 'u', port: 'out' }, to: { node: 'out', port: 'shape' } },
      ],
      output: 'out',
    },
  };
  return { ...doc, definitions: [...doc.definitions!, pair] };
}

describe('definitions outside a scene', () => {
  it('travel in saved files and share links unchanged', () => {
    const doc = pairScene();
    const saved = parseSaved(serializeForSave(doc), CATALOG);
    expect(saved.ok && saved.value.definitions).toEqual(doc.definitions);
    const shared = decodeShareHash(encodeShareHash(doc), CATALOG);
    expect(shared?.ok && shared.value.definitions).toEqual(doc.definitions);
    expect(shared?.ok && shared.value.nodes.filter((n) => n.kind === 'def.blob').map((n) => n.params.size)).toEqual([
      0.5, 0.8,
    ]);
  });

  it('bundles a definition with what it uses, and a file of it reads back', () => {
    const bundle = bundleOf(pairScene(), 'pair')!;
    expect(bundle.definitions.map((d) => d.id)).toEqual(['blob', 'pair']);
    const r = parseDefinitionFile(definitionFileText(bundle), 'pair.sdfdef.json');
    expect(r).toEqual({ ok: true, bundle });
  });

  it('refuses a bad definition file naming the file, the place and the problem', () => {
    const bundle = bundleOf(pairScene(), 'pair')!;
    const broken = JSON.parse(definitionFileText(bundle));
    broken.definitions[0].graph.nodes[1].params.radius = 'big';
    const r = parseDefinitionFile(JSON.stringify(broken), 'pair.sdfdef.json');
    expect(r.ok).toBe(false);
    expect(!r.ok && r.message).toMatch(
      /^pair\.sdfdef\.json: error: definitions\[0\]\.graph\.nodes\[1\]\.params\.radius: /,
    );
    expect(parseDefinitionFile('{"format":"sdfgraph-definition"', 'x.json')).toMatchObject({
      ok: false,
      message: expect.stringMatching(/^x\.json: not JSON/),
    });
    expect(parseDefinitionFile('{"format":"other"}', 'y.json')).toEqual({
      ok: false,
      message: 'y.json: not a definition file: "format" must be "sdfgraph-definition".',
    });
  });

  it('merges a bundle into a scene: same content reused, a clash renamed with its users', () => {
    const bundle = bundleOf(pairScene(), 'pair')!;
    const same = mergeBundle(pairScene(), bundle);
    expect(same.doc.definitions!.map((d) => d.id)).toEqual(['blob', 'pair']);
    // A scene whose "blob" is another definition: the incoming one comes in as "blob2", and "pair" uses it.
    const other = blobScene();
    (other.definitions![0] as GraphDefinition).graph.nodes[1].params.radius = 2;
    const r = mergeBundle(other, bundle);
    expect(r.doc.definitions!.map((d) => d.id)).toEqual(['blob', 'blob2', 'pair']);
    const pair = r.doc.definitions![2] as GraphDefinition;
    expect(pair.graph.nodes.filter((n) => n.kind.startsWith('def.')).map((n) => n.kind)).toEqual([
      definitionKind('blob2'),
      definitionKind('blob2'),
      'def.output',
    ]);
    expect(r.main).toBe('pair');
    expect(mergeBundle(emptyScene(), bundle).doc.definitions!.map((d) => d.id)).toEqual(['blob', 'pair']);
  });

  it('makes definition ids from titles', () => {
    expect(freshDefinitionId('Chain link', [])).toBe('chainLink');
    expect(freshDefinitionId('Chain link', ['chainLink'])).toBe('chainLink2');
    expect(freshDefinitionId('3 rings!', [])).toBe('def3Rings');
    expect(freshDefinitionId('param', [])).toBe('param2');
    expect(freshDefinitionId('  ', [])).toBe('def');
  });
});
