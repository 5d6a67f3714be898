import { currentDoc, expect, openEditor, test } from '../fixtures';
import { crashPage, shot, waitSaved } from './support';

/**
 * The crash-loop guard: a page that dies after a new shader compiled but before it drew (a driver
 * crash, a GPU hang that takes the tab down) leaves a marker in localStorage; the next load opens
 * that scene in safe mode and says so, with a way out.
 */

type Doc = { nodes: { id: string }[] };
type R = { stop(): void; getOptions(): Record<string, unknown> };
type W = { __sdfgraph: { renderer: R } };

/** The page's drawing markers (one key a tab), joined; null when there are none. */
const markers = (page: import('@playwright/test').Page) =>
  page.evaluate(
    () =>
      Object.keys(localStorage)
        .filter((k) => k.startsWith('sdfgraph:drawing:'))
        .map((k) => localStorage.getItem(k))
        .join('\n') || null,
  );

const SAFE = {
  maxStepsCap: 64,
  shadows: false,
  aoStrength: 0,
  sssStrength: 0,
  glowStrength: 0,
  fogDensity: 0,
  reflectionBounces: 0,
  aaSamples: 1,
  aperture: 0,
  accumulate: false,
};

test('a page killed between compiling a scene and drawing it reopens that scene in safe mode, with a way out', async ({
  page,
  context,
}) => {
  await openEditor(page);
  await page.getByRole('button', { name: 'Capsule', exact: true }).click();
  await waitSaved(page);
  // Holds the page between compile and first frame: no animation loop, so nothing draws.
  await page.evaluate(() => (window as unknown as W).__sdfgraph.renderer.stop());
  await page.getByRole('button', { name: 'Torus', exact: true }).click();
  await expect.poll(() => markers(page)).toContain('torus1');
  const drawing = (await currentDoc(page)) as Doc;
  await crashPage(page);

  const next = await context.newPage();
  await openEditor(next);
  const banner = next.getByTestId('safe-mode-banner');
  await expect(banner).toContainText('Safe mode');
  await expect(banner).toContainText('few ray-march steps, no effects and a small image');
  // The scene it was drawing (the marker holds it even if the autosave had not caught up).
  expect(((await currentDoc(next)) as Doc).nodes.map((n) => n.id)).toEqual(drawing.nodes.map((n) => n.id));
  const safe = await next.evaluate(() => (window as unknown as W).__sdfgraph.renderer.getOptions());
  expect(safe).toMatchObject(SAFE);
  expect(safe.maxSteps as number).toBeLessThanOrEqual(64);
  expect(safe.pixelRatio as number).toBeLessThanOrEqual(0.5);
  await shot(next, 'safe-mode');

  // The way out: the scene's own options come back, and the banner goes.
  await banner.getByRole('button', { name: 'Draw normally' }).click();
  await expect(banner).toBeHidden();
  const normal = await next.evaluate(() => (window as unknown as W).__sdfgraph.renderer.getOptions());
  expect(normal.maxStepsCap).toBeGreaterThan(64);
  expect(normal.shadows).toBe(true);

  // Drawing worked this time, so the marker is gone and a reload opens normally.
  await expect.poll(() => markers(next)).toBeNull();
  await next.reload();
  await openEditor(next);
  await expect(next.getByTestId('safe-mode-banner')).toHaveCount(0);
});

test('a normal reload while a scene is still being confirmed is not a crash', async ({ page }) => {
  await openEditor(page);
  await page.evaluate(() => (window as unknown as W).__sdfgraph.renderer.stop());
  await page.getByRole('button', { name: 'Torus', exact: true }).click();
  await expect.poll(() => markers(page)).not.toBeNull();
  // pagehide clears the marker: only a page that dies keeps it.
  await page.reload();
  await openEditor(page);
  await expect(page.getByTestId('safe-mode-banner')).toHaveCount(0);
});

test("a tab opened while another tab is still drawing a new scene is not a crash, and the marker stays that tab's", async ({
  page,
  context,
}) => {
  await openEditor(page);
  await page.evaluate(() => (window as unknown as W).__sdfgraph.renderer.stop());
  await page.getByRole('button', { name: 'Torus', exact: true }).click();
  await expect.poll(() => markers(page)).toContain('torus1');
  const other = await context.newPage();
  await openEditor(other);
  await expect(other.getByTestId('safe-mode-banner')).toHaveCount(0);
  const tab = await page.evaluate(
    () =>
      (window as unknown as { __sdfgraph: { editor: { crashGuard: { tab: string } } } }).__sdfgraph.editor.crashGuard
        .tab,
  );
  expect(await other.evaluate((key) => localStorage.getItem(key), `sdfgraph:drawing:${tab}`)).toContain('torus1');
});
