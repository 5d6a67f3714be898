import { deflateSync } from 'fflate';
import { MAX_HASH_CHARS, MAX_SHARED_BYTES, SHARE_PREFIX, toBase64Url } from '../../apps/editor/src/store/share';
import { currentDoc, expect, openEditor, test } from '../fixtures';
import { shot, waitSaved } from './support';

/**
 * Share links are untrusted input of unbounded size. A decompression bomb (a few kilobytes that
 * inflate past the 4 MB scene limit) and a hash too long to be a scene are refused with a clear
 * message, quickly, and the scene in the editor stays exactly as it was.
 */

type Doc = { nodes: { id: string }[] };

test('a decompression bomb in a share link is refused and the current scene stays', async ({ page, context }) => {
  await openEditor(page);
  await page.getByRole('button', { name: 'Torus', exact: true }).click();
  await waitSaved(page);
  const before = await currentDoc(page);

  // 8 MB of zeros deflate to about 8 kB: a small link that would expand to twice the limit.
  const bomb = deflateSync(new Uint8Array(2 * MAX_SHARED_BYTES), { level: 9 });
  const hash = SHARE_PREFIX + toBase64Url(bomb);
  expect(hash.length).toBeLessThan(16_000);

  const page2 = await context.newPage();
  const t0 = Date.now();
  await openEditor(page2, `/${hash}`);
  const dialog = page2.getByRole('dialog', { name: 'Could not open the scene' });
  await expect(dialog).toContainText('share link');
  await expect(dialog).toContainText('expands to more than 4 MB; it was not opened');
  expect(Date.now() - t0).toBeLessThan(60_000);
  await shot(page2, 'share-bomb');
  expect(await currentDoc(page2)).toEqual(before);
  expect(((await currentDoc(page2)) as Doc).nodes.map((n) => n.id)).toContain('torus1');
  // The link is dropped from the address bar, so a reload does not try it again.
  expect(new URL(page2.url()).hash).toBe('');
  await page2.close();
});

test('a share hash too long to be a scene is refused before decoding, also when pasted into an open editor', async ({
  page,
}) => {
  await openEditor(page);
  await page.getByRole('button', { name: 'Capsule', exact: true }).click();
  await waitSaved(page);
  const before = await currentDoc(page);

  // One base64url character past the limit (the browser's URL limit is 2 MB).
  const payload = 'A'.repeat(MAX_HASH_CHARS + 1);
  const spent = await page.evaluate((h) => {
    const t = performance.now();
    window.location.hash = h;
    return new Promise<number>((resolve) =>
      window.addEventListener('hashchange', () => resolve(performance.now() - t), { once: true }),
    );
  }, SHARE_PREFIX + payload);
  const dialog = page.getByRole('dialog', { name: 'Could not open the scene' });
  await expect(dialog).toContainText(
    'The share link is too long (1,048,577 characters; a scene link has at most 1,048,576); it was not opened.',
  );
  expect(spent).toBeLessThan(5_000);
  expect(await currentDoc(page)).toEqual(before);
  await dialog.getByRole('button', { name: 'Close', exact: true }).first().click();

  // The same on a fresh load of such a link.
  // (A query makes it a new document rather than a hash change.)
  await openEditor(page, `/?fresh${SHARE_PREFIX}${payload}`);
  await expect(page.getByRole('dialog', { name: 'Could not open the scene' })).toContainText('too long');
  expect(await currentDoc(page)).toEqual(before);
});
