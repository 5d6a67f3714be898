import { describe, expect, it } from 'vitest';
import { CATALOG } from '@sdfgraph/compiler';
import { defaultScene } from '../defaultScene';
import { createDocumentStore } from './documentStore';
import { createLibrary, DEFINITIONS_KEY, exposableParams, makeGroup } from './library';
import { blobScene } from './testScenes';
import { bundleOf } from './definitionFiles';

describe('group library', () => {
  it('saves a group, reloads it and inserts real nodes with exposed params mapped', async () => {
    const data = new Map<string, unknown>();
    const storage = {
      get: async (k: string) => structuredClone(data.get(k)),
      set: async (k: string, v: unknown) => void data.set(k, structuredClone(v)),
    };
    const doc = defaultScene(CATALOG);
    const candidates = exposableParams(
      makeGroup(doc, ['sphere1', 'box1', 'translate1', 'smoothUnion1'], 'x', []).fragment,
    );
    expect(candidates.map((c) => `${c.node}.${c.param}`)).toContain('smoothUnion1.k');
    const group = makeGroup(doc, ['sphere1', 'box1', 'translate1', 'smoothUnion1', 'output'], 'Blob', [
      { node: 'smoothUnion1', param: 'k', label: 'blend' },
    ]);
    expect(group.fragment.nodes).toHaveLength(4);
    expect(group.fragment.edges).toHaveLength(3);

    const lib = createLibrary(storage);
    await lib.add(group);
    const again = createLibrary(storage);
    await again.load();
    expect(again.state.getState().groups.map((g) => g.name)).toEqual(['Blob']);

    const docs = createDocumentStore(doc, CATALOG);
    const ids = docs.getState().insertFragment(again.state.getState().groups[0].fragment, { x: 0, y: 300 });
    expect(ids).toBeInstanceOf(Map);
    again.recordInstance(again.state.getState().groups[0], ids as Map<string, string>);
    const inst = again.state.getState().instances[0];
    expect(inst.exposed).toEqual([{ node: 'smoothUnion2', param: 'k', label: 'blend' }]);
    expect(docs.getState().doc.nodes).toHaveLength(doc.nodes.length + 4);
  });

  // Issue 17, item 5: each tab wrote its whole list, so of two tabs each making a group one was lost.
  it('keeps the groups two tabs make at the same time, and a removal in one tab removes only that group', async () => {
    const data = new Map<string, unknown>();
    const storage = {
      get: async (k: string) => structuredClone(data.get(k)),
      set: async (k: string, v: unknown) => void data.set(k, structuredClone(v)),
    };
    const doc = defaultScene(CATALOG);
    const tabA = createLibrary(storage);
    const tabB = createLibrary(storage);
    await tabA.load();
    await tabB.load();
    await tabA.add(makeGroup(doc, ['sphere1'], 'From A', [], 1));
    await tabB.add(makeGroup(doc, ['box1'], 'From B', [], 2));
    const stored = () => (data.get('sdfgraph:library') as { name: string }[]).map((g) => g.name);
    expect(stored()).toEqual(['From A', 'From B']);
    expect(tabB.state.getState().groups.map((g) => g.name)).toEqual(['From A', 'From B']);
    // Tab A still shows only its own group; removing it leaves B's.
    await tabA.remove(tabA.state.getState().groups[0].id);
    expect(stored()).toEqual(['From B']);
    expect(tabA.state.getState().groups.map((g) => g.name)).toEqual(['From B']);
    const reloaded = createLibrary(storage);
    await reloaded.load();
    expect(reloaded.state.getState().groups.map((g) => g.name)).toEqual(['From B']);
  });

  it('keeps definitions beside the groups: saved from one tab, kept across a reload, unreadable entries untouched', async () => {
    const data = new Map<string, unknown>([[DEFINITIONS_KEY, [{ key: 'future', kind: 'from a newer version' }]]]);
    const storage = {
      get: async (k: string) => structuredClone(data.get(k)),
      set: async (k: string, v: unknown) => void data.set(k, structuredClone(v)),
    };
    const scene = blobScene();
    const tabA = createLibrary(storage);
    const tabB = createLibrary(storage);
    await Promise.all([tabA.load(), tabB.load()]);
    await tabA.addDefinition(bundleOf(scene, 'blob')!);
    await tabB.addDefinition({
      ...bundleOf(scene, 'blob')!,
      definitions: [{ ...scene.definitions![0], name: 'Other' }],
    });
    const reloaded = createLibrary(storage);
    await reloaded.load();
    expect(reloaded.state.getState().definitions.map((d) => [d.name, d.main])).toEqual([
      ['Blob', 'blob'],
      ['Other', 'blob'],
    ]);
    expect(reloaded.state.getState().definitions[0].definitions).toEqual(scene.definitions);
    await reloaded.removeDefinition(reloaded.state.getState().definitions[0].key);
    expect((data.get(DEFINITIONS_KEY) as { key: string; name?: string }[]).map((d) => d.name ?? d.key)).toEqual([
      'future',
      'Other',
    ]);
    // The group list is untouched by definitions.
    expect(data.has('sdfgraph:library')).toBe(false);
  });
});
