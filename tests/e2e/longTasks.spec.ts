import { compileCount, currentDoc, dragWire, expect, openEditor, test } from '../fixtures';
import { mainThreadTasks, type Task, type TaskReport } from '../support/traceTasks';
import type { Browser, Page } from '@playwright/test';

/**
 * Long main-thread tasks of the edits a user makes (issue 13): adding a node, wiring it into the
 * scene and exporting a PNG. Each is measured by a Chromium trace of the editor's renderer main
 * thread, which gives every task's wall time and its thread CPU time; the CPU time is what the
 * editor's own code costs and does not grow when other processes load the machine, so the
 * assertions are on it (under 100 ms each), and the wall times are reported beside it. The
 * `longtask` PerformanceObserver's entries are reported too (wall time, what a user feels).
 */

const LIMIT_MS = 100;
const VIEWER = { pixelRatio: 0.5, maxFrames: 4 };
// Few categories: a trace of a minute-long export in more of them outgrows what Playwright hands back.
const CATEGORIES = ['toplevel', 'devtools.timeline', 'blink.user_timing'];

type H = {
  renderer: { needsFrame(): boolean; stats: { frames: number } };
  editor: { live: { state: { getState(): { pending: boolean } } } };
};
type W = { __sdfgraph: H; __longTasks: { start: number; ms: number }[]; __statusWaits: { t: number; ms: number }[] };

/** The queries that wait for a program's link (WebGL 2.0 has no way to ask without waiting, short of KHR_parallel_shader_compile). */
const STATUS_QUERIES = ['getProgramParameter', 'getProgramInfoLog', 'getShaderParameter', 'getShaderInfoLog'];

async function open(page: Page): Promise<void> {
  await page.addInitScript(
    ({ viewer, queries }) => {
      localStorage.setItem('sdfgraph:layout', JSON.stringify({ viewer }));
      const w = window as unknown as W;
      w.__longTasks = [];
      // Times every status query: one that waits for a link holds the page for that long.
      w.__statusWaits = [];
      for (const name of queries) {
        const proto = WebGL2RenderingContext.prototype as unknown as Record<string, (...a: unknown[]) => unknown>;
        const query = proto[name];
        proto[name] = function (this: WebGL2RenderingContext, ...args: unknown[]) {
          const t = performance.now();
          const answer = query.apply(this, args);
          w.__statusWaits.push({ t, ms: performance.now() - t });
          return answer;
        };
      }
      new PerformanceObserver((list) => {
        for (const e of list.getEntries()) w.__longTasks.push({ start: e.startTime, ms: e.duration });
      }).observe({ type: 'longtask', buffered: true });
    },
    { viewer: VIEWER, queries: STATUS_QUERIES },
  );
  await openEditor(page);
  await settle(page);
}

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

/** Runs `act` under a trace and returns the renderer main thread's tasks between its two marks. */
async function traced(
  browser: Browser,
  page: Page,
  name: string,
  act: () => Promise<void>,
): Promise<TaskReport & { statusWaitMs: number }> {
  await browser.startTracing(page, { categories: CATEGORIES });
  const t0 = await page.evaluate((n) => (performance.mark(`${n}:start`), performance.now()), name);
  await act();
  await page.evaluate((n) => performance.mark(`${n}:end`), name);
  const trace = JSON.parse((await browser.stopTracing()).toString('utf8'));
  const report = mainThreadTasks(trace, `${name}:start`, `${name}:end`);
  const statusWaitMs = await page.evaluate(
    (t) => Math.round(Math.max(0, ...(window as unknown as W).__statusWaits.filter((e) => e.t >= t).map((e) => e.ms))),
    t0,
  );
  const observed = await page.evaluate(
    (t) => (window as unknown as W).__longTasks.filter((e) => e.start >= t).map((e) => Math.round(e.ms)),
    t0,
  );
  const list = (tasks: Task[]) => tasks.map((t) => `${t.cpuMs}/${t.wallMs} ${t.what}`).join('; ');
  const text =
    `by CPU: ${list(report.longest)} | by wall: ${list(report.longestWall)} | longtask observer: ` +
    `${observed.join(', ') || 'none'} | longest program status query: ${statusWaitMs} ms`;
  test.info().annotations.push({ type: `${name}: longest tasks (cpu/wall ms, what ran)`, description: text });
  console.log(`[${name}] ${text}`);
  return { ...report, statusWaitMs };
}

test('adding a node, wiring it and exporting a PNG run no main-thread task over 100 ms of CPU', async ({
  page,
  browser,
}) => {
  test.setTimeout(360_000);
  await open(page);
  const compiles = await compileCount(page);

  const add = await traced(browser, page, 'add-node', async () => {
    await page.getByRole('button', { name: 'Sphere', exact: true }).click();
    await settle(page);
  });
  expect(await compileCount(page), 'an unconnected node compiles nothing').toBe(compiles);
  const added = ((await currentDoc(page)) as { nodes: { id: string }[] }).nodes.at(-1)!.id;

  await page.getByRole('button', { name: 'Frame all' }).click();
  // The view animates to the new frame (200 ms); the wire is dragged between the handles' final places.
  await settle(page);
  await page.waitForTimeout(1000);
  const connect = await traced(browser, page, 'connect', async () => {
    await dragWire(page, added, 'unionN1', 'shapes');
    await expect.poll(() => compileCount(page), { timeout: 60_000 }).toBe(compiles + 1);
    await settle(page);
  });

  const exported = await traced(browser, page, 'export-png', async () => {
    await page.getByRole('button', { name: 'Export PNG' }).click();
    const dialog = page.getByRole('dialog', { name: 'Export PNG' });
    await dialog.getByLabel('Image width').fill('320');
    await dialog.getByLabel('Image height').fill('180');
    await dialog.getByLabel('Samples per pixel').fill('2');
    await Promise.all([
      page.waitForEvent('download', { timeout: 180_000 }),
      dialog.getByRole('button', { name: 'Export image' }).click(),
    ]);
  });

  // A save writes the document and moves the save state (unsaved, saving, saved): a status line
  // and the tab title, never the whole editor drawn again.
  const saves = [add, connect].flatMap((r) => r.heavy.filter((t) => /autosave|idb-keyval/.test(t.what)));
  expect(
    saves.filter((t) => t.cpuMs > 15).map((t) => `${t.cpuMs} ms: ${t.what}`),
    'autosave tasks over 15 ms of CPU',
  ).toEqual([]);
  for (const [name, r] of [
    ['add-node', add],
    ['connect', connect],
    ['export-png', exported],
  ] as const) {
    expect(r.tasks, `${name}: tasks traced`).toBeGreaterThan(0);
    expect(
      r.longest.filter((t) => t.cpuMs > LIMIT_MS).map((t) => `${t.cpuMs} ms: ${t.what}`),
      `${name}: tasks over ${LIMIT_MS} ms of CPU`,
    ).toEqual([]);
  }
});
