import { readFile } from 'node:fs/promises';
import { CURRENT_VERSION } from '@sdfgraph/graph';
import { currentDoc, expect, openEditor, test } from '../fixtures';
import { shot, waitSaved } from './support';

/**
 * Storage faults: two tabs saving the same scene, and a full disk. Neither may lose work silently.
 */

type Doc = { name?: string; nodes: { id: string }[] };
/** The texts of the drafts a tab has loaded. */
const draftTexts = (page: import('@playwright/test').Page) =>
  page.evaluate(() =>
    (
      window as unknown as {
        __sdfgraph: { editor: { autosave: { drafts: { state: { getState(): { drafts: { text: string }[] } } } } } };
      }
    ).__sdfgraph.editor.autosave.drafts.state
      .getState()
      .drafts.map((d) => d.text),
  );
const ids = async (page: import('@playwright/test').Page) => ((await currentDoc(page)) as Doc).nodes.map((n) => n.id);

test("two tabs editing: the later save never overwrites the other tab's work; both versions are kept", async ({
  context,
}) => {
  const a = await context.newPage();
  await openEditor(a);
  const b = await context.newPage();
  await openEditor(b);

  // Tab A saves first.
  await a.getByRole('button', { name: 'Torus', exact: true }).click();
  await waitSaved(a);
  // Tab B, opened before that save, now saves too: it must not write over A's torus.
  await b.getByRole('button', { name: 'Capsule', exact: true }).click();
  const notice = b.getByTestId('conflict-banner');
  await expect(notice).toContainText('Changed in another tab');
  await expect(b.getByTestId('save-status')).toHaveAttribute('data-status', 'conflict');
  await expect(b.getByTestId('save-status')).toContainText('Saved as a draft');
  await shot(b, 'two-tabs-conflict');

  // A third tab opens what is autosaved: A's version, with B's kept as a draft.
  const c = await context.newPage();
  await openEditor(c);
  expect(await ids(c)).toContain('torus1');
  expect(await ids(c)).not.toContain('capsule1');
  await c.getByRole('button', { name: 'Drafts (1)' }).click();
  const drafts = c.getByRole('list', { name: 'Drafts' }).getByRole('listitem');
  await expect(drafts).toHaveCount(1);
  await expect(drafts.first()).toContainText('kept when another tab had saved first');
  expect(await draftTexts(c)).toEqual([expect.stringContaining('"capsule1"')]);
  // (Opening a draft here would make it this tab's scene, and so the autosaved one.)
  await c.close();

  // B keeps its own version: it takes the slot, and A's version becomes the draft.
  await notice.getByRole('button', { name: "Keep this tab's version" }).click();
  await expect(notice).toBeHidden();
  await waitSaved(b);
  const d = await context.newPage();
  await openEditor(d);
  expect(await ids(d)).toContain('capsule1');
  await d.getByRole('button', { name: 'Drafts (1)' }).click();
  const kept = d
    .getByRole('list', { name: 'Drafts' })
    .getByRole('listitem')
    .filter({ hasText: 'kept when a tab chose to keep its own version' });
  await expect(kept).toHaveCount(1);
  expect(await draftTexts(d)).toEqual([expect.stringContaining('"torus1"')]);
  await d.close();

  // A edits again: now A is the later one, gets the notice, and can take B's version instead.
  await a.getByRole('button', { name: 'Box', exact: true }).click();
  const noticeA = a.getByTestId('conflict-banner');
  await expect(noticeA).toBeVisible();
  await noticeA.getByRole('button', { name: "Open the other tab's version" }).click();
  await expect(noticeA).toBeHidden();
  await expect.poll(() => ids(a)).toContain('capsule1');
  // One Undo brings A's own version back.
  await a.getByRole('button', { name: 'Undo', exact: true }).click();
  await expect.poll(() => ids(a)).toContain('torus1');

  // Any draft opens from the Drafts dialog, as one undoable step.
  const e = await context.newPage();
  await openEditor(e);
  await e.getByRole('button', { name: /^Drafts/ }).click();
  const replaced = e
    .getByRole('list', { name: 'Drafts' })
    .getByRole('listitem')
    .filter({ hasText: 'kept when a tab chose to keep its own version' });
  await replaced.getByRole('button', { name: 'Open' }).click();
  await expect.poll(() => ids(e)).toEqual(expect.arrayContaining(['torus1']));
  expect(await ids(e)).not.toContain('capsule1');
});

test('storage full: autosave failure is shown, the work stays in memory and can be saved to a file', async ({
  page,
}) => {
  await openEditor(page);
  const cdp = await page.context().newCDPSession(page);
  const origin = new URL(page.url()).origin;
  // A real quota of one byte: IndexedDB writes fail with QuotaExceededError.
  await cdp.send('Storage.overrideQuotaForOrigin', { origin, quotaSize: 1 });
  await page.getByRole('button', { name: 'Torus', exact: true }).click();
  const status = page.getByTestId('save-status');
  await expect(status).toHaveAttribute('data-status', 'error');
  await expect(status).toHaveText('Autosave failed');
  const banner = page.getByTestId('storage-banner');
  await expect(banner).toContainText(
    'Browser storage is full, so autosave failed. Save the scene to a file to keep your work.',
  );
  await expect(banner).toContainText('Your work is still here in this tab');
  await page.getByRole('tab', { name: /Problems/ }).click();
  await expect(page.getByRole('list', { name: 'Problems' })).toContainText('Browser storage is full');
  await shot(page, 'storage-full');

  // Editing goes on in memory.
  await page.getByRole('button', { name: 'Capsule', exact: true }).click();
  const doc = (await currentDoc(page)) as Doc;
  expect(doc.nodes.map((n) => n.id)).toEqual(expect.arrayContaining(['torus1', 'capsule1']));
  await expect(status).toHaveAttribute('data-status', 'error');

  // The offered way out: the scene as a file.
  const [download] = await Promise.all([
    page.waitForEvent('download'),
    banner.getByRole('button', { name: 'Download scene file' }).click(),
  ]);
  const text = await readFile((await download.path())!, 'utf8');
  expect(JSON.parse(text)).toEqual({ ...doc, format: 'sdfgraph', version: CURRENT_VERSION });

  // Space comes back: the next change saves everything, and a reload has it.
  await cdp.send('Storage.overrideQuotaForOrigin', { origin });
  await page.getByRole('button', { name: 'Box', exact: true }).click();
  await waitSaved(page);
  await expect(banner).toBeHidden();
  const saved = await currentDoc(page);
  await page.reload();
  await openEditor(page);
  expect(await currentDoc(page)).toEqual(saved);
});
