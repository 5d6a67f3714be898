import { readFile } from 'node:fs/promises';
import type { Page } from '@playwright/test';
import { serializeDocument, type SceneDocument } from '@sdfgraph/graph';
import { encodeShareHash } from '../../apps/editor/src/store/share';
import { currentDoc, expect, openEditor, test } from '../fixtures';
import { shot, waitSaved } from './support';

/**
 * Issue 17 ("No lost work, no frozen tab"), the editor's part: the last edit before a reload, a value
 * the format refuses, a stored scene that does not parse, and a share link opened over saved work.
 */

type Doc = SceneDocument;
const ids = async (page: Page) => ((await currentDoc(page)) as Doc).nodes.map((n) => n.id);

/** Waits for the editor after a navigation the test made itself (a reload), as openEditor does after its own. */
async function ready(page: Page): Promise<void> {
  await page.waitForFunction(
    () => {
      type H = {
        renderer: { stats: { frames: number } } | null;
        editor: { live: { state: { getState(): { result: unknown; diagnostics: unknown[] } } } };
      };
      const h = (window as unknown as { __sdfgraph?: H }).__sdfgraph;
      return (
        !!h?.renderer &&
        (h.renderer.stats.frames > 0 ||
          (!h.editor.live.state.getState().result && h.editor.live.state.getState().diagnostics.length > 0))
      );
    },
    undefined,
    { timeout: 60_000 },
  );
}

/** Writes the autosave slot directly (idb-keyval's database), as an earlier editor version left it. */
async function writeSlot(page: Page, value: unknown): Promise<void> {
  await page.evaluate(
    (slot) =>
      new Promise<void>((resolve, reject) => {
        const open = indexedDB.open('keyval-store');
        open.onupgradeneeded = () => open.result.createObjectStore('keyval');
        open.onerror = () => reject(open.error);
        open.onsuccess = () => {
          const tx = open.result.transaction('keyval', 'readwrite');
          tx.objectStore('keyval').put(slot, 'sdfgraph:autosave');
          tx.oncomplete = () => {
            open.result.close();
            resolve();
          };
          tx.onerror = () => reject(tx.error);
        };
      }),
    value,
  );
}

// Item 6: 14 of 16 reloads within 300 ms of an edit lost it (the pagehide IndexedDB write never lands).
test('an edit survives a reload 0, 50 and 150 ms after it', async ({ page }) => {
  test.setTimeout(300_000);
  await openEditor(page);
  await waitSaved(page);
  const added: string[] = [];
  for (const [i, ms] of [0, 50, 150].entries()) {
    // A real edit through the palette, then a reload well inside the 600 ms autosave interval.
    await page.getByRole('button', { name: 'Capsule', exact: true }).click();
    added.push(`capsule${i + 1}`);
    const edited = (await currentDoc(page)) as Doc;
    expect(edited.nodes.map((n) => n.id)).toEqual(expect.arrayContaining(added));
    if (ms > 0) await page.waitForTimeout(ms);
    await page.reload();
    await ready(page);
    expect(await currentDoc(page), `the scene after a reload ${ms} ms after the edit`).toEqual(edited);
    // It is written to the autosave slot too, so the next reload has it even without the copy.
    await waitSaved(page);
  }
  expect(
    await page.evaluate(() => Object.keys(localStorage).filter((k) => k.startsWith('sdfgraph:last-edit:'))),
  ).toEqual([]);
  await expect(page.getByRole('button', { name: /^Drafts/ })).toHaveCount(0);
});

// Item 1: the field took 5000000, the format refused it, and the next load lost the whole scene.
test('Max distance 5000000 is refused with a message and the scene still reloads', async ({ page }) => {
  await openEditor(page);
  await page.getByRole('tab', { name: 'Render' }).click();
  const entry = page.getByRole('textbox', { name: 'Max distance value' });
  const before = ((await currentDoc(page)) as Doc).render?.maxDistance;
  await entry.fill('5000000');
  await entry.press('Enter');
  await expect(page.getByRole('alert').filter({ hasText: 'Max distance' })).toHaveText(
    'Max distance must be between 1 and 10000 (got 5000000).',
  );
  await expect(entry).toHaveAttribute('aria-invalid', 'true');
  expect(((await currentDoc(page)) as Doc).render?.maxDistance).toBe(before);
  // A value in range is taken, and the scene comes back after a reload.
  await entry.fill('250');
  await entry.press('Enter');
  await expect(page.getByRole('alert').filter({ hasText: 'Max distance' })).toHaveCount(0);
  await waitSaved(page);
  const saved = await currentDoc(page);
  expect((saved as Doc).render?.maxDistance).toBe(250);
  await page.reload();
  await ready(page);
  expect(await currentDoc(page)).toEqual(saved);
});

// Item 1: about 28 wheel ticks out, "Use view as scene camera" stored an eye at about 7.9e6.
test('a view too far out is not stored as the scene camera, and says why', async ({ page }) => {
  await openEditor(page);
  const before = ((await currentDoc(page)) as Doc).camera;
  // The view where the wheel leaves it (set directly: the zoom per tick belongs to the controls).
  await page.evaluate(() => {
    type C = { eye: number[]; target: number[]; up: number[]; fov: number };
    const r = (window as unknown as { __sdfgraph: { renderer: { setCamera(c: C): void; getCamera(): C } } }).__sdfgraph
      .renderer;
    r.setCamera({ ...r.getCamera(), eye: [0, 3_400_000, 7_900_000], target: [0, 0, 0] });
  });
  await page.getByRole('button', { name: 'Use view as scene camera' }).click();
  await expect(page.getByRole('alert').filter({ hasText: 'scene camera' })).toContainText(
    'This view was not stored as the scene camera, since a scene file could not hold it: camera.eye[1] must be ' +
      'between -1000000 and 1000000. Zoom in and try again.',
  );
  expect(((await currentDoc(page)) as Doc).camera).toEqual(before);
});

// Item 1: a stored scene that fails to parse was dropped without a word.
test('a stored scene that does not parse is kept as a draft, reported, and offered as a download', async ({ page }) => {
  test.setTimeout(300_000);
  await openEditor(page);
  await page.getByRole('button', { name: 'Torus', exact: true }).click();
  await waitSaved(page);
  // What an earlier version saved after Max distance 5000000 was typed.
  const bad = serializeDocument({
    ...((await currentDoc(page)) as Doc),
    name: 'Far out',
    render: { maxDistance: 5_000_000 },
  });
  await writeSlot(page, { text: bad, savedAt: Date.now(), rev: 7, tab: 'old' });
  await page.reload();
  await ready(page);

  const banner = page.getByTestId('restore-banner');
  await expect(banner).toContainText('The autosaved scene could not be opened.');
  await expect(banner).toContainText('It is kept unchanged under Drafts');
  await expect(banner.getByRole('list', { name: 'Problems of the saved scene' }).getByRole('listitem')).toHaveText([
    /^error: render\.maxDistance: render\.maxDistance must be /,
  ]);
  await shot(page, 'unreadable-autosave');
  const [download] = await Promise.all([
    page.waitForEvent('download'),
    banner.getByRole('button', { name: 'Download saved scene' }).click(),
  ]);
  expect(download.suggestedFilename()).toBe('far-out.sdfgraph.json');
  expect(await readFile((await download.path())!, 'utf8')).toBe(bad);

  // The next edit saves over the slot; the draft stays, across reloads.
  await page.getByRole('button', { name: 'Box', exact: true }).click();
  await waitSaved(page);
  await page.reload();
  await ready(page);
  await expect(page.getByTestId('restore-banner')).toHaveCount(0);
  await page.getByRole('button', { name: 'Drafts (1)' }).click();
  const drafts = page.getByRole('list', { name: 'Drafts' }).getByRole('listitem');
  await expect(drafts).toHaveCount(1);
  await expect(drafts.first()).toContainText('Far out');
  await expect(drafts.first()).toContainText('the autosaved scene, which could not be opened');
  const [again] = await Promise.all([
    page.waitForEvent('download'),
    drafts.first().getByRole('button', { name: 'Download' }).click(),
  ]);
  expect(await readFile((await again.path())!, 'utf8')).toBe(bad);
});

// Item 4: a share link replaced the autosaved work, and the next save overwrote it.
test('opening a share link over saved work keeps that work as a draft', async ({ page }) => {
  // Three loads, each compiling its scene in a software renderer.
  test.setTimeout(300_000);
  await openEditor(page);
  await page.getByRole('button', { name: 'Torus', exact: true }).click();
  await waitSaved(page);
  const work = await currentDoc(page);
  const shared: Doc = {
    format: 'sdfgraph',
    version: 1,
    name: 'Shared sphere',
    nodes: [
      { id: 'sphere1', kind: 'sdf.sphere', params: { radius: 1 }, position: { x: 0, y: 0 } },
      { id: 'output', kind: 'scene.output', params: {}, position: { x: 300, y: 0 } },
    ],
    edges: [{ from: { node: 'sphere1', port: 'out' }, to: { node: 'output', port: 'shape' } }],
    output: 'output',
  };
  // At load: the restored work is replaced by the link's scene.
  await openEditor(page, `/${encodeShareHash(shared)}`);
  expect(await ids(page)).toEqual(['sphere1', 'output']);
  await expect(page.getByRole('button', { name: 'Drafts (1)' })).toBeVisible();
  await waitSaved(page);
  // In an open editor (a link pasted into the address bar): the same, and the toast says so.
  await page.getByRole('button', { name: 'Box', exact: true }).click();
  const edited = await currentDoc(page);
  const opened = page.getByRole('status').filter({ hasText: 'Opened the shared scene.' });
  // (The load's own toast first goes, after its 3 s.)
  await expect(opened).toHaveCount(0);
  await page.evaluate((hash) => (window.location.hash = hash), encodeShareHash({ ...shared, name: 'Second link' }));
  await expect(opened).toContainText(
    'Opened the shared scene. Your previous work is kept under Drafts, and Undo returns to it.',
  );
  expect(((await currentDoc(page)) as Doc).name).toBe('Second link');
  await waitSaved(page);

  // The link's scene is now the autosaved one; the work each link replaced is a draft, and opens again.
  await page.reload();
  await ready(page);
  expect(((await currentDoc(page)) as Doc).name).toBe('Second link');
  await page.getByRole('button', { name: 'Drafts (2)' }).click();
  const drafts = page.getByRole('list', { name: 'Drafts' }).getByRole('listitem');
  await expect(drafts).toHaveCount(2);
  await expect(drafts.filter({ hasText: 'kept when another scene was opened over it' })).toHaveCount(2);
  // Newest first: the edited first link's scene, then the work the first link replaced.
  const texts = await page.evaluate(() =>
    (
      window as unknown as {
        __sdfgraph: { editor: { autosave: { drafts: { state: { getState(): { drafts: { text: string }[] } } } } } };
      }
    ).__sdfgraph.editor.autosave.drafts.state
      .getState()
      .drafts.map((d) => JSON.parse(d.text)),
  );
  expect(texts).toEqual([work, edited]);
  await drafts.nth(1).getByRole('button', { name: 'Open' }).click();
  expect(await currentDoc(page)).toEqual(work);
});
