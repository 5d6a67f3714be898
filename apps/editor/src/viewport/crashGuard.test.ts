import { describe, expect, it } from 'vitest';
import { CATALOG } from '@sdfgraph/compiler';
import { parseDocument } from '@sdfgraph/graph';
import { defaultScene } from '../defaultScene';
import { createCrashGuard, DRAWING_PREFIX, type MarkerStorage } from './crashGuard';
import type { TabLiveness } from './tabLocks';

function memory(): MarkerStorage & { data: Map<string, string> } {
  const data = new Map<string, string>();
  return {
    data,
    getItem: (k) => data.get(k) ?? null,
    setItem: (k, v) => void data.set(k, v),
    removeItem: (k) => void data.delete(k),
    key: (i) => [...data.keys()][i] ?? null,
    get length() {
      return data.size;
    },
  };
}

/** The tabs of one browser: a tab is alive from its guard's creation until `close`. */
function tabs() {
  const alive = new Set<string>();
  const liveness: TabLiveness = { hold: (tab) => void alive.add(tab), aliveTabs: async () => new Set(alive) };
  return { liveness, close: (tab: string) => alive.delete(tab) };
}

/** Options for a guard in tab `tab` of `browser`, with animation frames that never come unless given. */
const inTab = (browser: ReturnType<typeof tabs>, tab: string, raf: (fn: () => void) => void = () => {}) => ({
  tab,
  liveness: browser.liveness,
  raf,
});
const KEY = `${DRAWING_PREFIX}a`;

/** A requestAnimationFrame stand-in that runs queued callbacks one animation frame at a time. */
function frames() {
  let queue: (() => void)[] = [];
  return {
    raf: (fn: () => void) => void queue.push(fn),
    run(n: number) {
      for (let i = 0; i < n; i++) {
        const q = queue;
        queue = [];
        q.forEach((f) => f());
      }
    },
  };
}

describe('crash guard', () => {
  const doc = defaultScene(CATALOG);

  it('keeps the marker, with the scene, until a frame and a few animation frames after it', async () => {
    const storage = memory();
    const f = frames();
    const g = createCrashGuard(storage, { ...inTab(tabs(), 'a', f.raf), goodFrames: 3 });
    expect(await g.takeLeftover()).toBeNull();
    g.arm(doc);
    const marker = JSON.parse(storage.data.get(KEY)!);
    const back = parseDocument(marker.text, CATALOG);
    expect(back.ok && back.value).toEqual(doc);
    f.run(5);
    expect(storage.data.has(KEY)).toBe(true);
    g.frame();
    f.run(2);
    expect(storage.data.has(KEY)).toBe(true);
    f.run(1);
    expect(storage.data.has(KEY)).toBe(false);
  });

  it('a page that died armed leaves the marker for the next load, which takes it once', async () => {
    const storage = memory();
    const browser = tabs();
    createCrashGuard(storage, { ...inTab(browser, 'a'), now: () => 1000 }).arm(doc);
    browser.close('a');
    const next = createCrashGuard(storage, inTab(browser, 'b'));
    expect(await next.takeLeftover()).toEqual({ tab: 'a', at: 1000, text: expect.stringContaining('"format"') });
    expect([...storage.data.keys()]).toEqual([]);
    expect(await createCrashGuard(storage, inTab(browser, 'c')).takeLeftover()).toBeNull();
  });

  it('a tab still drawing is no crash for a tab opened beside it; once that tab dies, its marker is', async () => {
    const storage = memory();
    const browser = tabs();
    // Tab a compiles in the background: armed, no frame yet.
    createCrashGuard(storage, { ...inTab(browser, 'a'), now: () => 1000 }).arm(doc);
    const b = createCrashGuard(storage, inTab(browser, 'b'));
    b.arm(doc);
    const c = createCrashGuard(storage, inTab(browser, 'c'));
    expect(await c.takeLeftover()).toBeNull();
    expect([...storage.data.keys()].sort()).toEqual([`${DRAWING_PREFIX}a`, `${DRAWING_PREFIX}b`]);
    browser.close('a');
    expect(await c.takeLeftover()).toMatchObject({ tab: 'a', at: 1000 });
    // b's marker is b's: untouched while b lives, and never a leftover for b itself.
    expect([...storage.data.keys()]).toEqual([`${DRAWING_PREFIX}b`]);
    expect(await b.takeLeftover()).toBeNull();
  });

  it("without a way to tell live tabs (no Web Locks), every other page's marker counts, as a crash might", async () => {
    const storage = memory();
    const unknown: TabLiveness = { hold: () => {}, aliveTabs: async () => null };
    const a = createCrashGuard(storage, { tab: 'a', liveness: unknown, raf: () => {} });
    a.arm(doc);
    storage.setItem('sdfgraph:drawing', JSON.stringify({ at: 5, text: null }));
    const next = createCrashGuard(storage, { tab: 'b', liveness: unknown, raf: () => {} });
    expect((await next.takeLeftover())?.tab).toBe('a');
    expect(await a.takeLeftover()).toBeNull();
  });

  it('a newer arm is confirmed only by its own frames; disarm and pagehide clear', () => {
    const storage = memory();
    const f = frames();
    const g = createCrashGuard(storage, { ...inTab(tabs(), 'a', f.raf), goodFrames: 2 });
    g.arm(doc);
    g.frame();
    f.run(1);
    g.arm(doc);
    f.run(3);
    expect(storage.data.has(KEY)).toBe(true);
    g.disarm();
    expect(storage.data.has(KEY)).toBe(false);
    g.arm(doc);
    const target = new EventTarget() as unknown as Window;
    g.attach(target);
    target.dispatchEvent(new Event('pagehide'));
    expect(storage.data.has(KEY)).toBe(false);
  });
});
