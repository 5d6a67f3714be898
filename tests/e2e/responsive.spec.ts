import { readFile } from 'node:fs/promises';
import { compileCount, currentDoc, dragWire, expect, openEditor, test } from '../fixtures';
import type { Page } from '@playwright/test';

/**
 * The page answers while the GPU works (issue 13), watched by a `longtask` PerformanceObserver in
 * the editor page: while a structural edit's shader compiles and its picture is drawn, and while a
 * PNG export draws, no main-thread task takes over 100 ms; the new picture comes within the compile
 * plus one frame; an edit that leaves the shader as it is compiles nothing; an idle preview
 * converges to the full-resolution accumulated image and then stops drawing. Every long task since
 * the edit or the export's start is reported as an annotation (the click handlers and the graph
 * compile before a shader compile are not the renderer's). On SwiftShader a frame here takes about
 * a second and the first link and draw of a new program seconds.
 */

const MAX_FRAMES = 6;
/** Progressive frames and adaptive resolution on (the defaults), at half resolution to keep passes short. */
const VIEWER = { pixelRatio: 0.5, maxFrames: MAX_FRAMES };

type Stats = { frames: number; scale: number; accumulatedFrames: number; compiles: number; frameTimeMs: number | null };
type R = { stats: Stats; needsFrame(): boolean; on(name: string, fn: (payload: never) => void): () => void };
type Probe = {
  longTasks: { start: number; ms: number }[];
  compiles: { t: number; ms: number; cached: boolean }[];
  frames: { t: number; ms: number | null }[];
};
type W = {
  __sdfgraph: { renderer: R; editor: { live: { state: { getState(): { pending: boolean } } } } };
  __probe: Probe;
};

async function openWithProbe(page: Page): Promise<void> {
  await page.addInitScript((viewer) => {
    localStorage.setItem('sdfgraph:layout', JSON.stringify({ viewer }));
    const probe: Probe = { longTasks: [], compiles: [], frames: [] };
    (window as unknown as W).__probe = probe;
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) probe.longTasks.push({ start: e.startTime, ms: e.duration });
    }).observe({ type: 'longtask', buffered: true });
  }, VIEWER);
  await openEditor(page);
  await page.evaluate(() => {
    const w = window as unknown as W;
    const r = w.__sdfgraph.renderer;
    r.on('compile', (c: { ms: number; cached: boolean }) =>
      w.__probe.compiles.push({ t: performance.now(), ms: c.ms, cached: c.cached }),
    );
    r.on('frame', (s: Stats) => w.__probe.frames.push({ t: performance.now(), ms: s.frameTimeMs }));
  });
}

const stats = (page: Page) => page.evaluate(() => ({ ...(window as unknown as W).__sdfgraph.renderer.stats }));
const pageNow = (page: Page) => page.evaluate(() => performance.now());
const longTasksSince = (page: Page, t: number) =>
  page.evaluate(
    (t0) => (window as unknown as W).__probe.longTasks.filter((e) => e.start >= t0).map((e) => Math.round(e.ms)),
    t,
  );

/** Waits until nothing is pending in the live view and the renderer has nothing left to draw. */
async function settle(page: Page): Promise<void> {
  await expect
    .poll(
      () =>
        page.evaluate(() => {
          const h = (window as unknown as W).__sdfgraph;
          return !h.editor.live.state.getState().pending && !h.renderer.needsFrame();
        }),
      { timeout: 180_000, intervals: [250] },
    )
    .toBe(true);
}

test('an idle preview converges to the sharp accumulated image at full scale, then stops drawing', async ({ page }) => {
  test.setTimeout(240_000);
  await openWithProbe(page);
  await settle(page);
  const done = await stats(page);
  expect(done.scale).toBe(1);
  expect(done.accumulatedFrames).toBe(MAX_FRAMES);
  // The picture on screen is the scene at the canvas's full size (hundreds of shades, not a blank).
  const shown = await page.evaluate(() => {
    const r = (
      window as unknown as {
        __sdfgraph: {
          renderer: { canvas: HTMLCanvasElement; readPixels(): { width: number; height: number; data: Uint8Array } };
        };
      }
    ).__sdfgraph.renderer;
    const px = r.readPixels();
    const colours = new Set<number>();
    for (let i = 0; i < px.data.length; i += 4)
      colours.add((px.data[i] << 16) | (px.data[i + 1] << 8) | px.data[i + 2]);
    return { size: [px.width, px.height], canvas: [r.canvas.width, r.canvas.height], colours: colours.size };
  });
  expect(shown.size).toEqual(shown.canvas);
  expect(shown.colours).toBeGreaterThan(500);
  await page.waitForTimeout(2000);
  const later = await stats(page);
  expect(later.frames, 'frames drawn while idle').toBe(done.frames);
  expect(later).toMatchObject({ scale: 1, accumulatedFrames: MAX_FRAMES });
});

test('structural edits: an unconnected node compiles nothing, a wire to the output compiles once, and no task blocks the page', async ({
  page,
}) => {
  test.setTimeout(300_000);
  await openWithProbe(page);
  await settle(page);
  const compiles = await compileCount(page);
  const framesBefore = (await stats(page)).frames;
  const t0 = await pageNow(page);

  // A node that does not reach the output: byte-identical GLSL, so no compile and nothing redrawn.
  await page.getByRole('button', { name: 'Sphere', exact: true }).click();
  const added = ((await currentDoc(page)) as { nodes: { id: string }[] }).nodes.at(-1)!.id;
  await settle(page);
  expect(await compileCount(page)).toBe(compiles);
  expect((await stats(page)).frames, 'frames drawn for an edit that changes nothing').toBe(framesBefore);

  // Wired into the scene's union: one compile; the old image stays until the new one is complete.
  await page.getByRole('button', { name: 'Frame all' }).click();
  await page.waitForTimeout(400);
  const tEdit = await pageNow(page);
  await dragWire(page, added, 'unionN1', 'shapes');
  await expect.poll(() => compileCount(page), { timeout: 60_000 }).toBe(compiles + 1);
  await expect
    .poll(() => page.evaluate((t) => (window as unknown as W).__probe.frames.filter((f) => f.t > t).length, tEdit), {
      timeout: 120_000,
    })
    .toBeGreaterThan(0);
  const { compile, first } = await page.evaluate((t) => {
    const p = (window as unknown as W).__probe;
    const compile = p.compiles.find((c) => c.t > t)!;
    return { compile, first: p.frames.find((f) => f.t > compile.t)! };
  }, tEdit);
  expect(compile.cached).toBe(false);
  // The new picture comes within the compile plus one frame (that frame's tiles drawn as fast as
  // the GPU finishes them), plus a few tasks.
  const compileStart = compile.t - compile.ms;
  expect(first.t - compileStart).toBeLessThan(compile.ms + first.ms! + 1000);
  await settle(page);
  // From the compile's end (the click and drop before it are React's and the graph compiler's
  // work; without KHR_parallel_shader_compile the program's first status query waits for the
  // driver's link, see docs/reliability.md) to the new picture: drawing never holds the page.
  const all = await longTasksSince(page, t0);
  test.info().annotations.push({ type: 'long tasks from the first edit (ms)', description: all.join(', ') || 'none' });
  const drawing = await page.evaluate(
    ([a, b]) =>
      (window as unknown as W).__probe.longTasks
        .filter((e) => e.start >= a && e.start <= b)
        .map((e) => Math.round(e.ms)),
    [compile.t, first.t],
  );
  expect(
    drawing.filter((ms) => ms > 100),
    'main-thread tasks over 100 ms while drawing the new picture',
  ).toEqual([]);

  // Undo twice (the wire, then the node): the cache answers both shaders, nothing compiles.
  const beforeUndo = await compileCount(page);
  await page.getByRole('button', { name: 'Undo', exact: true }).click();
  await page.getByRole('button', { name: 'Undo', exact: true }).click();
  await settle(page);
  expect(await compileCount(page)).toBe(beforeUndo);
});

test('Export PNG renders in pieces: the page answers, the progress bar moves, Cancel stops it, and a small export downloads', async ({
  page,
}) => {
  test.setTimeout(300_000);
  await openWithProbe(page);
  await settle(page);
  await page.getByRole('button', { name: 'Export PNG' }).click();
  const dialog = page.getByRole('dialog', { name: 'Export PNG' });
  // The defaults: 1280 x 720, 16 samples (minutes on SwiftShader).
  await expect(dialog.getByLabel('Image width')).toHaveValue('1280');
  await expect(dialog.getByLabel('Samples per pixel')).toHaveValue('16');
  // From the export's start (opening the dialog is React's work, not the renderer's).
  const t0 = await pageNow(page);
  await dialog.getByRole('button', { name: 'Export image' }).click();
  const bar = dialog.getByRole('progressbar', { name: 'Export progress' });
  await expect.poll(async () => Number(await bar.getAttribute('value')), { timeout: 120_000 }).toBeGreaterThan(0);
  // Once the bar moves, the compile is over and tiles are drawing.
  const tRendering = await pageNow(page);
  const first = Number(await bar.getAttribute('value'));
  await expect.poll(async () => Number(await bar.getAttribute('value')), { timeout: 60_000 }).toBeGreaterThan(first);
  await page.waitForTimeout(3000);
  // A click is handled at once while the export renders.
  const tClick = Date.now();
  await dialog.getByRole('button', { name: 'Cancel' }).click();
  await expect(dialog).toBeHidden({ timeout: 5000 });
  expect(Date.now() - tClick).toBeLessThan(5000);
  test.info().annotations.push({
    type: 'long tasks from the export click (ms)',
    description: (await longTasksSince(page, t0)).join(', ') || 'none',
  });
  expect(
    (await longTasksSince(page, tRendering)).filter((ms) => ms > 100),
    'main-thread tasks over 100 ms while the export draws',
  ).toEqual([]);

  // A small export runs to the end and downloads a PNG of the size asked for.
  await page.getByRole('button', { name: 'Export PNG' }).click();
  await dialog.getByLabel('Image width').fill('64');
  await dialog.getByLabel('Image height').fill('48');
  await dialog.getByLabel('Samples per pixel').fill('2');
  const [download] = await Promise.all([
    page.waitForEvent('download', { timeout: 120_000 }),
    dialog.getByRole('button', { name: 'Export image' }).click(),
  ]);
  const png = await readFile((await download.path())!);
  expect([...png.subarray(1, 4)].map((c) => String.fromCharCode(c)).join('')).toBe('PNG');
  expect([png.readUInt32BE(16), png.readUInt32BE(20)]).toEqual([64, 48]);
});
