import { describe, expect, it } from 'vitest';
import { CATALOG } from '@sdfgraph/compiler';
import { createDocumentStore } from './store/documentStore';
import { extractFragment, parseFragment } from './store/fragment';
import { blobScene } from './store/testScenes';
import { emptyScene } from './defaultScene';
import { insertWithDefinitions, withDefinitions } from './definitionActions';
import type { Editor } from './editor';

describe('copy and paste of instances between scenes', () => {
  it('carries the definitions the copied instances use, added to the other scene in one undo step', () => {
    const from = blobScene();
    const text = JSON.stringify(withDefinitions(from, extractFragment(from, ['blob2'])));
    const docs = createDocumentStore(emptyScene(), CATALOG);
    const r = insertWithDefinitions({ docs } as unknown as Editor, parseFragment(text)!, { x: 0, y: 0 });
    expect(r).toEqual(new Map([['blob2', 'blob1']]));
    expect(docs.getState().doc.definitions).toEqual(from.definitions);
    expect(docs.getState().doc.nodes.find((n) => n.id === 'blob1')).toMatchObject({
      kind: 'def.blob',
      params: { size: 0.8 },
    });
    docs.getState().undo();
    expect(docs.getState().doc.definitions ?? []).toEqual([]);
    expect(docs.getState().doc.nodes).toHaveLength(1);
  });

  it('refuses a clipboard whose definitions are not valid, changing nothing', () => {
    const docs = createDocumentStore(emptyScene(), CATALOG);
    const before = docs.getState().doc;
    const frag = {
      format: 'sdfgraph-fragment' as const,
      version: 1 as const,
      nodes: [{ id: 'x1', kind: 'def.x', params: {}, position: { x: 0, y: 0 } }],
      edges: [],
      definitions: [{ id: 'x', name: 'X' }] as never,
    };
    const r = insertWithDefinitions({ docs } as unknown as Editor, frag, { x: 0, y: 0 });
    expect(r).toMatch(/^The paste was refused: the definitions it carries have problems\. error: definitions\[0\]/);
    expect(docs.getState().doc).toBe(before);
  });
});
