import { describe, expect, it } from 'vitest';
import { CATALOG } from '@sdfgraph/compiler';
import { createDocumentStore } from './documentStore';
import { AUTOSAVE_KEY, createAutosave, type AsyncStorage } from './autosave';
import { LAST_EDIT_PREFIX, reconcileLastEdits, type SyncStorage } from './lastEdit';
import type { Draft } from './drafts';
import { emptyScene } from '../defaultScene';

/**
 * IndexedDB as a page being unloaded sees it: once `unloading` is set, writes never complete (the
 * page is gone before the transaction commits), so nothing they carry reaches `data`.
 */
function idb(): AsyncStorage & { data: Map<string, unknown>; unloading: boolean } {
  const data = new Map<string, unknown>();
  const never = new Promise<void>(() => {});
  const m = {
    data,
    unloading: false,
    get: async (k: string) => structuredClone(data.get(k)),
    set: (k: string, v: unknown) => (m.unloading ? never : Promise.resolve(void data.set(k, structuredClone(v)))),
    update: (k: string, fn: (old: unknown) => unknown) =>
      m.unloading ? never : Promise.resolve(void data.set(k, structuredClone(fn(structuredClone(data.get(k)))))),
  };
  return m;
}

/** localStorage: synchronous, so a write made during pagehide is there for the next page. */
function local(): SyncStorage & { data: Map<string, string> } {
  const data = new Map<string, string>();
  return {
    data,
    getItem: (k) => data.get(k) ?? null,
    setItem: (k, v) => void data.set(k, v),
    removeItem: (k) => void data.delete(k),
    get length() {
      return data.size;
    },
    key: (i) => [...data.keys()][i] ?? null,
  };
}

/** A page of the editor over the two storages; `hide()` is what the browser fires on reload or close. */
function page(db: ReturnType<typeof idb>, ls: SyncStorage, tabId: string) {
  const docs = createDocumentStore(emptyScene(), CATALOG);
  const autosave = createAutosave(docs, db, CATALOG, { debounceMs: 600, tabId, lastEdit: ls });
  const target = new EventTarget() as unknown as Window;
  autosave.attach(target);
  return { docs, autosave, hide: () => target.dispatchEvent(new Event('pagehide')) };
}

const ids = (doc: { nodes: { id: string }[] } | null) => doc?.nodes.map((n) => n.id);
const slotIds = (db: ReturnType<typeof idb>) => ids(JSON.parse((db.data.get(AUTOSAVE_KEY) as { text: string }).text));

// Issue 17, item 6: the pagehide flush is an IndexedDB read-then-write that cannot finish during unload.
describe('the last edit before a reload or close', () => {
  it('survives though the IndexedDB write never finishes, and is then saved to the slot', async () => {
    const db = idb();
    const ls = local();
    const first = page(db, ls, 'A');
    await first.autosave.restore();
    first.docs.getState().addNode('sdf.sphere', { x: 0, y: 0 });
    await first.autosave.flush();
    expect(slotIds(db)).toEqual(['output', 'sphere1']);
    // An edit, then a reload before the autosave interval: the flush starts but dies with the page.
    first.docs.getState().addNode('sdf.box', { x: 0, y: 0 });
    db.unloading = true;
    first.hide();
    db.unloading = false;
    expect(slotIds(db)).toEqual(['output', 'sphere1']);
    expect([...ls.data.keys()]).toEqual([`${LAST_EDIT_PREFIX}A`]);

    const next = page(db, ls, 'B');
    const restored = await next.autosave.restore();
    expect(ids(restored)).toEqual(['output', 'sphere1', 'box1']);
    next.docs.getState().replaceDocument(restored!, { undoable: false });
    await next.autosave.flush();
    expect(slotIds(db)).toEqual(['output', 'sphere1', 'box1']);
    expect(ls.data.size).toBe(0);
    expect(next.autosave.drafts.state.getState().drafts).toEqual([]);
  });

  it('writes nothing when everything is saved, and drops its copy once the flush lands', async () => {
    const db = idb();
    const ls = local();
    const p = page(db, ls, 'A');
    await p.autosave.restore();
    p.hide();
    expect(ls.data.size).toBe(0);
    p.docs.getState().addNode('sdf.sphere', { x: 0, y: 0 });
    p.hide();
    expect(ls.data.size).toBe(1);
    await p.autosave.flush();
    expect(ls.data.size).toBe(0);
  });

  it('keeps the copy of a closed tab as a draft when another tab saved after it', async () => {
    const db = idb();
    const ls = local();
    const a = page(db, ls, 'A');
    const b = page(db, ls, 'B');
    await a.autosave.restore();
    await b.autosave.restore();
    a.docs.getState().addNode('sdf.torus', { x: 0, y: 0 });
    db.unloading = true;
    a.hide();
    db.unloading = false;
    b.docs.getState().addNode('sdf.box', { x: 0, y: 0 });
    await b.autosave.flush();

    const next = page(db, ls, 'C');
    expect(ids(await next.autosave.restore())).toEqual(['output', 'box1']);
    const drafts = db.data.get('sdfgraph:drafts') as Draft[];
    expect(drafts.map((d) => [d.id, d.reason, ids(JSON.parse(d.text))])).toEqual([
      ['A', 'unload', ['output', 'torus1']],
    ]);
    expect(ls.data.size).toBe(0);
  });

  it('opens the newest copy made on top of the saved revision; older ones become drafts', () => {
    const copy = (tab: string, savedAt: number, baseRev: number) => ({ tab, text: `t${tab}`, savedAt, baseRev });
    const slot = { text: 'saved', rev: 4, tab: 'Z' };
    const r = reconcileLastEdits(
      [copy('A', 1, 4), copy('B', 2, 3), copy('C', 3, 4), { ...copy('D', 4, 2), text: 'saved' }],
      slot,
    );
    expect(r.open?.tab).toBe('C');
    expect(r.drafts.map((e) => e.tab)).toEqual(['A', 'B']);
    expect(r.saved.map((e) => e.tab)).toEqual(['D']);
    // A save of the copy's own tab that landed after the copy was made is older than the copy.
    expect(reconcileLastEdits([copy('Z', 5, 3)], slot).open?.tab).toBe('Z');
  });
});
