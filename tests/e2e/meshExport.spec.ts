import { readFile } from 'node:fs/promises';
import type { Page } from '@playwright/test';
import { sampleDocument } from '@sdfgraph/compiler';
import type { SceneDocument } from '@sdfgraph/graph';
import { expect, openEditor, test, viewportHash } from '../fixtures';

/**
 * Export mesh (issue 14) from the editor's dialog: the bounds box drawn over the view, an STL and a
 * GLB exported at resolution 32 in the worker with the triangle count the dialog reports, the page
 * answering meanwhile (animation frames keep coming; in a Chromium trace from the click to the
 * download, no task of the page's main thread takes over 200 ms of CPU), Cancel stopping a long
 * export, and an unbounded scene refused with its message.
 */

type Probe = { frames: number };
type W = {
  __probe: Probe;
  __sdfgraph: { store: { getState(): { replaceDocument(d: SceneDocument, o?: { undoable: boolean }): void } } };
};

async function openWith(page: Page, doc: SceneDocument): Promise<void> {
  await page.addInitScript(() => {
    const probe: Probe = { frames: 0 };
    (window as unknown as W).__probe = probe;
    const tick = () => {
      probe.frames++;
      requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  });
  await openEditor(page);
  await page.evaluate(
    (d) => (window as unknown as W).__sdfgraph.store.getState().replaceDocument(d, { undoable: false }),
    doc,
  );
  // The view has compiled and drawn the scene: from here on the page's own work is the export's.
  await viewportHash(page);
}

/** A red sphere beside a blue box, named so that the file name is known. */
function scene(): SceneDocument {
  return { ...sampleDocument('op.union', 0), name: 'Mesh Test' };
}

async function openDialog(page: Page) {
  await page.getByRole('button', { name: 'Export mesh' }).click();
  const dialog = page.getByRole('dialog', { name: 'Export mesh' });
  await expect(dialog).toBeVisible();
  return dialog;
}

test('exports STL and GLB from the dialog in a worker while the page answers', async ({ page, browser }) => {
  // Two exports, one traced, each with a worker start-up that loads the mesher: generous on 2 loaded cores.
  test.setTimeout(240_000);
  await openWith(page, scene());
  const dialog = await openDialog(page);
  // The bounds as a box over the 3D view: its 12 edges.
  await expect(page.getByTestId('mesh-bounds-overlay').locator('line')).toHaveCount(12);
  await expect(dialog.getByLabel('Bounds min x')).not.toHaveValue('');
  await dialog.getByLabel('Resolution (cells along the longest side)').fill('32');
  await expect(dialog.getByTestId('mesh-estimate')).toHaveText(/About [\d,]+ triangles\./);
  // MESH_DIALOG_SHOT=path keeps a picture of the dialog with its bounds box, to look at.
  if (process.env.MESH_DIALOG_SHOT) await page.screenshot({ path: process.env.MESH_DIALOG_SHOT });

  for (const format of ['stl', 'glb'] as const) {
    await dialog.getByLabel('Mesh format').selectOption(format);
    const before = await page.evaluate(() => ({
      t: performance.now(),
      frames: (window as unknown as W).__probe.frames,
    }));
    // The STL export runs traced: the main thread's tasks with their CPU time.
    const traced = format === 'stl';
    if (traced) await browser.startTracing(page, { categories: ['toplevel', 'disabled-by-default-devtools.timeline'] });
    const download = page.waitForEvent('download');
    await dialog.getByRole('button', { name: 'Export mesh' }).click();
    const file = await download;
    const tasks = traced ? mainThreadTasks(JSON.parse((await browser.stopTracing()).toString('utf8'))) : null;
    expect(file.suggestedFilename()).toBe(`mesh-test.${format}`);
    const bytes = await readFile((await file.path())!);
    const result = dialog.getByTestId('mesh-result');
    await expect(result).toBeVisible();
    const reported = Number(await result.getAttribute('data-triangles'));
    expect(reported).toBeGreaterThan(100);
    expect(format === 'stl' ? stlTriangles(bytes) : glbTriangles(bytes)).toBe(reported);
    await expect(result).toContainText(`mesh-test.${format}: ${reported.toLocaleString('en')} triangles`);

    const after = await page.evaluate(() => ({
      t: performance.now(),
      frames: (window as unknown as W).__probe.frames,
    }));
    const longest = (key: keyof Task) => Math.max(...(tasks ?? []).map((t) => t[key])).toFixed(1);
    test.info().annotations.push({
      type: `${format} export`,
      description:
        `${Math.round(after.t - before.t)} ms, ${after.frames - before.frames} frames` +
        (tasks
          ? `, ${tasks.length} main-thread tasks, ` +
            `longest ${longest('cpuMs')} ms CPU / ${longest('wallMs')} ms wall`
          : ''),
    });
    if (tasks) {
      expect(tasks.length).toBeGreaterThan(10);
      // Thread CPU time, not wall time: on a loaded machine a short task can wait for a core far longer.
      expect(tasks.filter((t) => t.cpuMs > 200)).toEqual([]);
    }
    // Frames kept coming: at least one per 250 ms of the export on average.
    expect(after.frames - before.frames).toBeGreaterThanOrEqual(Math.floor((after.t - before.t) / 250));
  }
});

/** One task of the page's main thread in a Chromium trace: its wall and thread CPU time. */
interface Task {
  wallMs: number;
  cpuMs: number;
}

type TraceEvent = {
  name: string;
  ph: string;
  pid: number;
  tid: number;
  dur?: number;
  tdur?: number;
  args?: { name?: string };
};

/** The top-level tasks (RunTask) on the renderer main threads (CrRendererMain) of a trace. */
function mainThreadTasks(trace: { traceEvents: TraceEvent[] }): Task[] {
  const main = new Set(
    trace.traceEvents
      .filter((e) => e.ph === 'M' && e.name === 'thread_name' && e.args?.name === 'CrRendererMain')
      .map((e) => `${e.pid}:${e.tid}`),
  );
  return trace.traceEvents
    .filter(
      (e) =>
        e.ph === 'X' &&
        (e.name === 'RunTask' || e.name === 'ThreadControllerImpl::RunTask') &&
        main.has(`${e.pid}:${e.tid}`),
    )
    .map((e) => ({ wallMs: (e.dur ?? 0) / 1000, cpuMs: (e.tdur ?? e.dur ?? 0) / 1000 }));
}

test('Cancel stops a long export; nothing is downloaded', async ({ page }) => {
  await openWith(page, scene());
  const dialog = await openDialog(page);
  await dialog.getByLabel('Resolution (cells along the longest side)').fill('1024');
  let downloads = 0;
  page.on('download', () => downloads++);
  await dialog.getByRole('button', { name: 'Export mesh' }).click();
  await expect(dialog.getByLabel('Mesh export progress')).toBeVisible();
  await dialog.getByRole('button', { name: 'Cancel' }).click();
  await expect(dialog.getByLabel('Mesh export progress')).toBeHidden();
  await expect(dialog.getByRole('button', { name: 'Export mesh' })).toBeEnabled();
  await expect(dialog.getByRole('alert')).toHaveCount(0);
  await page.waitForTimeout(500);
  expect(downloads).toBe(0);
});

test('an unbounded scene asks for bounds, and exports once they are given', async ({ page }) => {
  await openWith(page, { ...sampleDocument('sdf.plane', 0), name: 'Floor' });
  const dialog = await openDialog(page);
  await expect(dialog.getByRole('alert')).toContainText(/bound/i);
  await expect(dialog.getByRole('button', { name: 'Export mesh' })).toBeDisabled();
  const values = { 'min x': '-1', 'min y': '-1', 'min z': '-1', 'max x': '1', 'max y': '0.5', 'max z': '1' };
  for (const [k, v] of Object.entries(values)) await dialog.getByLabel(`Bounds ${k}`).fill(v);
  await dialog.getByLabel('Resolution (cells along the longest side)').fill('16');
  const download = page.waitForEvent('download');
  await dialog.getByRole('button', { name: 'Export mesh' }).click();
  const bytes = await readFile((await (await download).path())!);
  expect(stlTriangles(bytes)).toBe(Number(await dialog.getByTestId('mesh-result').getAttribute('data-triangles')));
});

/** Binary STL: 80-byte header, uint32 triangle count, 50 bytes a triangle. */
function stlTriangles(bytes: Buffer): number {
  const n = bytes.readUInt32LE(80);
  expect(bytes.length).toBe(84 + 50 * n);
  return n;
}

/** Binary glTF: 'glTF' magic, then the JSON chunk; triangles are the index accessors' counts / 3. */
function glbTriangles(bytes: Buffer): number {
  expect(bytes.subarray(0, 4).toString('latin1')).toBe('glTF');
  expect(bytes.readUInt32LE(8)).toBe(bytes.length);
  const jsonLength = bytes.readUInt32LE(12);
  const gltf = JSON.parse(bytes.subarray(20, 20 + jsonLength).toString('utf8')) as {
    meshes: { primitives: { indices?: number; attributes: { POSITION: number } }[] }[];
    accessors: { count: number }[];
  };
  let triangles = 0;
  for (const m of gltf.meshes)
    for (const p of m.primitives)
      triangles +=
        (p.indices !== undefined ? gltf.accessors[p.indices].count : gltf.accessors[p.attributes.POSITION].count) / 3;
  return triangles;
}
