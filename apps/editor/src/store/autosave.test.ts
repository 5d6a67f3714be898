import { describe, expect, it, vi } from 'vitest';
import { CATALOG } from '@sdfgraph/compiler';
import { createDocumentStore } from './documentStore';
import { createAutosave, type AsyncStorage } from './autosave';
import { emptyScene } from '../defaultScene';
import { serializeDocument } from '@sdfgraph/graph';
import type { Draft } from './drafts';
import { largeScene } from './testScenes';

function memory(): AsyncStorage & { data: Map<string, unknown>; fail: unknown } {
  const data = new Map<string, unknown>();
  const m = {
    data,
    fail: null as unknown,
    get: async (k: string) => data.get(k),
    set: async (k: string, v: unknown) => {
      if (m.fail) throw m.fail;
      data.set(k, v);
    },
  };
  return m;
}

describe('autosave', () => {
  it('debounces writes and reports unsaved then saved', async () => {
    vi.useFakeTimers();
    const docs = createDocumentStore(emptyScene(), CATALOG);
    const storage = memory();
    const a = createAutosave(docs, storage, CATALOG, { debounceMs: 500 });
    expect(a.state.getState().status).toBe('saved');
    docs.getState().addNode('sdf.sphere', { x: 0, y: 0 });
    docs.getState().addNode('sdf.box', { x: 0, y: 0 });
    expect(a.state.getState().status).toBe('unsaved');
    expect(storage.data.size).toBe(0);
    await vi.advanceTimersByTimeAsync(600);
    expect(a.state.getState().status).toBe('saved');
    const restored = await createAutosave(createDocumentStore(emptyScene(), CATALOG), storage, CATALOG).restore();
    expect(restored?.nodes.map((n) => n.id)).toEqual(['output', 'sphere1', 'box1']);
    vi.useRealTimers();
  });

  it('flushes at once on page hide', async () => {
    const docs = createDocumentStore(emptyScene(), CATALOG);
    const storage = memory();
    const a = createAutosave(docs, storage, CATALOG, { debounceMs: 60_000 });
    const target = new EventTarget() as unknown as Window;
    a.attach(target);
    docs.getState().addNode('sdf.sphere', { x: 0, y: 0 });
    target.dispatchEvent(new Event('pagehide'));
    await vi.waitFor(() => expect(a.state.getState().status).toBe('saved'));
    expect(storage.data.size).toBe(1);
    a.dispose();
  });

  it('shows a quota failure and recovers on the next good write', async () => {
    const docs = createDocumentStore(emptyScene(), CATALOG);
    const storage = memory();
    const a = createAutosave(docs, storage, CATALOG, { debounceMs: 10 });
    storage.fail = Object.assign(new Error('full'), { name: 'QuotaExceededError' });
    docs.getState().addNode('sdf.sphere', { x: 0, y: 0 });
    await a.flush();
    expect(a.state.getState().status).toBe('error');
    expect(a.state.getState().error).toMatch(/storage is full/i);
    storage.fail = null;
    await a.flush();
    expect(a.state.getState().status).toBe('saved');
    expect(a.state.getState().error).toBeNull();
    a.dispose();
  });

  it('saves during a long run of changes, at most one interval after the first unsaved change', async () => {
    vi.useFakeTimers();
    const docs = createDocumentStore(emptyScene(), CATALOG);
    const storage = memory();
    createAutosave(docs, storage, CATALOG, { debounceMs: 500 });
    docs.getState().addNode('sdf.sphere', { x: 0, y: 0 });
    // A slider drag: a change every 50 ms for 2 s never lets a debounce fire; a throttle saves.
    for (let i = 1; i <= 40; i++) {
      docs.getState().setParam('sphere1', 'radius', 0.5 + i / 100);
      await vi.advanceTimersByTimeAsync(50);
    }
    const saved = storage.data.get('sdfgraph:autosave') as { text: string };
    const radius = JSON.parse(saved.text).nodes[1].params.radius as number;
    expect(radius).toBeGreaterThanOrEqual(0.5 + 30 / 100);
    vi.useRealTimers();
  });

  it("never writes over another tab's newer save: the later tab's version goes to a draft", async () => {
    const storage = memory();
    const tabA = createDocumentStore(emptyScene(), CATALOG);
    const tabB = createDocumentStore(emptyScene(), CATALOG);
    const a = createAutosave(tabA, storage, CATALOG, { debounceMs: 60_000, tabId: 'A' });
    const b = createAutosave(tabB, storage, CATALOG, { debounceMs: 60_000, tabId: 'B' });
    await a.restore();
    await b.restore();
    tabA.getState().addNode('sdf.sphere', { x: 0, y: 0 });
    await a.flush();
    expect(a.state.getState().status).toBe('saved');
    tabB.getState().addNode('sdf.box', { x: 0, y: 0 });
    await b.flush();
    expect(b.state.getState().status).toBe('conflict');
    const slot = () =>
      JSON.parse((storage.data.get('sdfgraph:autosave') as { text: string }).text).nodes.map(
        (n: { id: string }) => n.id,
      );
    expect(slot()).toEqual(['output', 'sphere1']);
    expect(b.drafts.state.getState().drafts.map((d) => [d.id, d.reason])).toEqual([['B', 'conflict']]);
    // Later edits in B keep updating its draft, never the slot.
    tabB.getState().addNode('sdf.torus', { x: 0, y: 0 });
    await b.flush();
    expect(slot()).toEqual(['output', 'sphere1']);
    expect(JSON.parse(b.drafts.state.getState().drafts[0].text).nodes).toHaveLength(3);

    // B keeps its own: the slot takes B's scene, A's becomes a draft; A's next save then conflicts.
    await b.keepMine();
    expect(b.state.getState().conflict).toBeNull();
    expect(slot()).toEqual(['output', 'box1', 'torus1']);
    expect(b.drafts.state.getState().drafts.map((d) => d.reason)).toEqual(['replaced']);
    tabA.getState().addNode('sdf.capsule', { x: 0, y: 0 });
    await a.flush();
    expect(a.state.getState().status).toBe('conflict');
    expect(slot()).toEqual(['output', 'box1', 'torus1']);

    // A takes B's version instead; A's own stays as a draft.
    const theirs = await a.takeTheirs();
    expect(theirs?.nodes.map((n) => n.id)).toEqual(['output', 'box1', 'torus1']);
    expect(a.state.getState().conflict).toBeNull();
    await a.drafts.load();
    expect(a.drafts.state.getState().drafts.map((d) => d.id)).toContain('A');
  });

  // Issue 17, item 1: a stored scene that failed to parse was dropped, and the next edit overwrote it.
  it('keeps a stored scene that no longer parses as a draft, says why, and saves over the slot only after that', async () => {
    const storage = memory();
    const bad = serializeDocument({ ...emptyScene(), name: 'Far away', render: { maxDistance: 5_000_000 } });
    storage.data.set('sdfgraph:autosave', { text: bad, savedAt: 1234, rev: 3, tab: 'old' });
    const docs = createDocumentStore(emptyScene(), CATALOG);
    const a = createAutosave(docs, storage, CATALOG, { debounceMs: 60_000 });
    expect(await a.restore()).toBeNull();
    const problem = a.state.getState().restoreProblem!;
    expect(problem.lines).toHaveLength(1);
    expect(problem.lines[0]).toMatch(/^error: render\.maxDistance: render\.maxDistance must be /);
    expect(problem).toMatchObject({ name: 'Far away', text: bad, draftId: 'unreadable-saved-rev3' });
    const drafts = storage.data.get('sdfgraph:drafts') as Draft[];
    expect(drafts).toEqual([
      { id: 'unreadable-saved-rev3', name: 'Far away', text: bad, savedAt: 1234, reason: 'unreadable' },
    ]);
    // The next edit takes the slot (at the revision it held: no conflict), and the draft stays.
    docs.getState().addNode('sdf.sphere', { x: 0, y: 0 });
    await a.flush();
    expect(a.state.getState().status).toBe('saved');
    expect((storage.data.get('sdfgraph:autosave') as { rev: number }).rev).toBe(4);
    expect((storage.data.get('sdfgraph:drafts') as Draft[]).map((d) => d.text)).toEqual([bad]);
  });

  it('reports a stored scene that does not parse even when keeping the draft fails', async () => {
    const storage = memory();
    storage.data.set('sdfgraph:autosave', { text: '{"format":"sdfgraph","version":1}', savedAt: 1 });
    const a = createAutosave(createDocumentStore(emptyScene(), CATALOG), storage, CATALOG);
    storage.fail = Object.assign(new Error('full'), { name: 'QuotaExceededError' });
    expect(await a.restore()).toBeNull();
    expect(a.state.getState().restoreProblem).toMatchObject({
      draftId: null,
      text: '{"format":"sdfgraph","version":1}',
    });
    expect(a.state.getState().restoreProblem!.lines[0]).toMatch(/nodes/);
  });

  it('saves and restores a scene of 3.9 MB (over 4 MB written pretty)', async () => {
    const storage = memory();
    const docs = createDocumentStore(emptyScene(), CATALOG);
    const a = createAutosave(docs, storage, CATALOG, { debounceMs: 60_000 });
    const big = largeScene();
    docs.getState().replaceDocument(big);
    await a.flush();
    const restored = await createAutosave(createDocumentStore(emptyScene(), CATALOG), storage, CATALOG).restore();
    expect(restored).toEqual(big);
  });
});
