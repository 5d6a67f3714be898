import { test as base, expect, type Page } from '@playwright/test';

/**
 * Shared fixture for editor tests: every console error or uncaught page error fails the test, and
 * the viewer renders at half resolution without progressive frames (SwiftShader is slow, and a
 * single deterministic frame makes exact pixel comparisons possible).
 */
export const test = base.extend<{ consoleErrors: string[] }>({
  consoleErrors: [
    async ({ page, context }, use) => {
      const errors: string[] = [];
      page.on('console', (m) => {
        if (m.type() === 'error') errors.push(m.text());
      });
      page.on('pageerror', (e) => errors.push(`page error: ${e.message}`));
      // On the context, so every page a test opens (a second tab too) gets the same viewer settings.
      await context.addInitScript(() => {
        if (!localStorage.getItem('sdfgraph:layout')) {
          localStorage.setItem(
            'sdfgraph:layout',
            JSON.stringify({ viewer: { pixelRatio: 0.5, accumulate: false, adaptiveResolution: false } }),
          );
        }
      });
      await use(errors);
      expect(errors, 'console errors').toEqual([]);
    },
    { auto: true },
  ],
});

export { expect };

/**
 * Opens the editor and waits until the renderer exists and has drawn the scene (or, for a graph
 * that does not compile, until the compile has run and there is nothing to draw).
 */
export async function openEditor(page: Page, url = '/'): Promise<void> {
  await page.goto(url);
  await page.waitForFunction(
    () => {
      type H = {
        renderer: { stats: { frames: number } } | null;
        editor: { live: { state: { getState(): { result: unknown; diagnostics: unknown[] } } } };
      };
      const h = (window as unknown as { __sdfgraph?: H }).__sdfgraph;
      if (!h?.renderer) return false;
      const live = h.editor.live.state.getState();
      return h.renderer.stats.frames > 0 || (!live.result && live.diagnostics.length > 0);
    },
    undefined,
    { timeout: 60_000 },
  );
}

/**
 * Waits until the viewport has drawn everything pending, then returns a hash of its pixels
 * (readPixels of the last frame) so images can be compared exactly without moving megabytes.
 */
export async function viewportHash(page: Page): Promise<string> {
  return page.evaluate(async () => {
    type R = { needsFrame(): boolean; readPixels(): { width: number; height: number; data: Uint8Array } };
    const w = window as unknown as {
      __sdfgraph: { renderer: R; editor: { live: { state: { getState(): { pending: boolean } } } } };
    };
    const frame = () => new Promise((r) => requestAnimationFrame(r));
    for (let i = 0; i < 600; i++) {
      await frame();
      if (!w.__sdfgraph.editor.live.state.getState().pending && !w.__sdfgraph.renderer.needsFrame()) break;
    }
    await frame();
    const px = w.__sdfgraph.renderer.readPixels();
    let h = 2166136261;
    for (let i = 0; i < px.data.length; i++) h = Math.imul(h ^ px.data[i], 16777619);
    return `${px.width}x${px.height}:${(h >>> 0).toString(16)}`;
  });
}

/** The document currently in the editor's store. */
export async function currentDoc(page: Page): Promise<unknown> {
  return page.evaluate(
    () =>
      (window as unknown as { __sdfgraph: { store: { getState(): { doc: unknown } } } }).__sdfgraph.store.getState()
        .doc,
  );
}

/** How many shader programs the renderer has compiled. */
export async function compileCount(page: Page): Promise<number> {
  return page.evaluate(() =>
    (window as unknown as { __sdfgraph: { compileCount(): number } }).__sdfgraph.compileCount(),
  );
}

/** Drags a wire from one node's output to an input port of another, with real pointer moves. */
export async function dragWire(page: Page, from: string, to: string, port: string): Promise<void> {
  const src = page.locator(`.react-flow__handle.source[data-nodeid="${from}"][data-handleid="out"]`);
  const dst = page.locator(`.react-flow__handle.target[data-nodeid="${to}"][data-handleid="${port}"]`);
  const a = (await src.boundingBox())!;
  const b = (await dst.boundingBox())!;
  await page.mouse.move(a.x + a.width / 2, a.y + a.height / 2);
  await page.mouse.down();
  await page.mouse.move((a.x + b.x) / 2, (a.y + b.y) / 2 + 10, { steps: 6 });
  await page.mouse.move(b.x + b.width / 2, b.y + b.height / 2, { steps: 6 });
  await page.mouse.up();
}
