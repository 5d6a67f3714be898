import { describe, expect, it, vi } from 'vitest';
import { serializeDocument } from '@sdfgraph/graph';
import { bootEditor, createEditor, openShareHash } from './editor';
import { encodeShareHash } from './store/share';
import { emptyScene } from './defaultScene';
import { AUTOSAVE_KEY, type AsyncStorage } from './store/autosave';
import { DRAFTS_KEY, type Draft } from './store/drafts';
import { openDocument } from './actions';
import { DRAWING_PREFIX } from './viewport/crashGuard';

function memory(): AsyncStorage & { data: Map<string, unknown> } {
  const data = new Map<string, unknown>();
  return {
    data,
    get: async (k) => structuredClone(data.get(k)),
    set: async (k, v) => void data.set(k, structuredClone(v)),
  };
}

const shared = { ...emptyScene(), name: 'Shared scene' };
const work = () => {
  const doc = emptyScene();
  doc.name = 'My work';
  doc.nodes.push({
    id: 'torus1',
    kind: 'sdf.torus',
    params: { majorRadius: 1, minorRadius: 0.25 },
    position: { x: 0, y: 0 },
  });
  return doc;
};
const storedDrafts = async (s: ReturnType<typeof memory>) => {
  // The draft write is started before the scene is replaced; let it land.
  await new Promise((r) => setTimeout(r, 0));
  return ((s.data.get(DRAFTS_KEY) as Draft[] | undefined) ?? []).map((d) => [d.reason, JSON.parse(d.text).name]);
};

// Issue 17, item 4: a share link replaced the autosaved work, and the next save overwrote it.
describe('opening a scene over the work in the editor', () => {
  it('keeps the autosaved work as a draft when a share link opens at load', async () => {
    const storage = memory();
    storage.data.set(AUTOSAVE_KEY, { text: serializeDocument(work()), savedAt: 1, rev: 1 });
    const editor = createEditor({ storage, kv: null });
    await bootEditor(editor, encodeShareHash(shared));
    expect(editor.docs.getState().doc.name).toBe('Shared scene');
    expect(await storedDrafts(storage)).toEqual([['opened', 'My work']]);
    expect(editor.ui.getState().toasts.at(-1)?.text).toBe(
      'Opened the shared scene. Your previous work is kept under Drafts, and Undo returns to it.',
    );
  });

  it('keeps no draft of a scene that is an unchanged copy of what was opened', async () => {
    const storage = memory();
    const editor = createEditor({ storage, kv: null });
    // First visit: the default scene is the preset's.
    await bootEditor(editor, encodeShareHash(shared));
    openShareHash(editor, encodeShareHash({ ...shared, name: 'Another' }));
    expect(await storedDrafts(storage)).toEqual([]);
    // An edit makes it the user's work.
    editor.docs.getState().addNode('sdf.sphere', { x: 0, y: 0 });
    // (openDocument frames the graph on the next frame.)
    vi.stubGlobal('requestAnimationFrame', () => 0);
    openDocument(editor, work(), '"work.sdfgraph.json"');
    expect(await storedDrafts(storage)).toEqual([['opened', 'Another']]);
    expect(editor.ui.getState().toasts.at(-1)?.text).toBe(
      'Opened "work.sdfgraph.json". The previous scene is kept under Drafts, and Undo returns to it.',
    );
    vi.unstubAllGlobals();
  });
});

/** A localStorage stand-in. */
function local(entries: [string, string][] = []) {
  const data = new Map(entries);
  return {
    data,
    getItem: (k: string) => data.get(k) ?? null,
    setItem: (k: string, v: string) => void data.set(k, v),
    removeItem: (k: string) => void data.delete(k),
    key: (i: number) => [...data.keys()][i] ?? null,
    get length() {
      return data.size;
    },
  };
}

// A third tab took a second tab's marker for a crash and autosaved that tab's scene over the saved one.
describe('reopening after a page died while drawing', () => {
  it('opens the scene it was drawing in safe mode and keeps the different saved scene as a draft', async () => {
    const storage = memory();
    storage.data.set(AUTOSAVE_KEY, { text: serializeDocument(work()), savedAt: 1, rev: 1 });
    const kv = local([[`${DRAWING_PREFIX}dead`, JSON.stringify({ at: 2, text: serializeDocument(shared) })]]);
    const editor = createEditor({ storage, kv });
    await bootEditor(editor, '');
    expect(editor.ui.getState().safeMode).toBe(true);
    expect(editor.docs.getState().doc.name).toBe('Shared scene');
    expect(await storedDrafts(storage)).toEqual([['crash', 'My work']]);
    expect([...kv.data.keys()].filter((k) => k.startsWith(DRAWING_PREFIX))).toEqual([]);
  });

  it('keeps no draft when the saved scene is the one it was drawing', async () => {
    const storage = memory();
    storage.data.set(AUTOSAVE_KEY, { text: serializeDocument(work()), savedAt: 1, rev: 1 });
    const kv = local([[`${DRAWING_PREFIX}dead`, JSON.stringify({ at: 2, text: serializeDocument(work()) })]]);
    const editor = createEditor({ storage, kv });
    await bootEditor(editor, '');
    expect(editor.ui.getState().safeMode).toBe(true);
    expect(editor.docs.getState().doc.name).toBe('My work');
    expect(await storedDrafts(storage)).toEqual([]);
  });
});
