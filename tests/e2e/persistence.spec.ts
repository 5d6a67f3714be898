import { currentDoc, expect, openEditor, test } from '../fixtures';

type Doc = { name?: string; nodes: { id: string }[] };

test('a reload brings back the autosaved scene', async ({ page }) => {
  await openEditor(page);
  await page.getByRole('button', { name: 'Capsule', exact: true }).click();
  await expect(page.getByTestId('node-capsule1')).toBeVisible();
  await expect(page.getByTestId('save-status')).toHaveAttribute('data-status', 'saved');
  const saved = await currentDoc(page);
  await page.reload();
  await openEditor(page);
  expect(await currentDoc(page)).toEqual(saved);
  await expect(page.getByTestId('node-capsule1')).toBeVisible();
});

test('a bad file shows every problem and leaves the scene untouched', async ({ page }) => {
  await openEditor(page);
  const before = await currentDoc(page);
  const bad = {
    format: 'sdfgraph',
    version: 1,
    name: '<img src=x onerror=alert(1)>',
    nodes: [
      { id: 'a', kind: 'sdf.sphere', params: { radius: -3 }, position: { x: 0, y: 0 } },
      { id: 'b', kind: 'sdf.nope', params: {}, position: { x: 0, y: 0 } },
      { id: 'output', kind: 'scene.output', params: {}, position: { x: 0, y: 0 } },
    ],
    edges: [{ from: { node: 'a', port: 'out' }, to: { node: 'missing', port: 'shape' } }],
    output: 'output',
  };
  await page.locator('.sg-toolbar input[type=file]').setInputFiles({
    name: 'bad.sdfgraph.json',
    mimeType: 'application/json',
    buffer: Buffer.from(JSON.stringify(bad)),
  });
  const dialog = page.getByRole('dialog', { name: 'Could not open the scene' });
  await expect(dialog).toBeVisible();
  const problems = dialog.getByRole('list', { name: 'Import problems' }).getByRole('listitem');
  await expect(problems).toHaveCount(3);
  await expect(problems.nth(0)).toContainText('radius');
  await expect(problems.nth(1)).toContainText('sdf.nope');
  await expect(problems.nth(2)).toContainText('missing');
  await dialog.getByRole('button', { name: 'Close', exact: true }).first().click();
  expect(await currentDoc(page)).toEqual(before);

  // Not JSON at all.
  await page
    .locator('.sg-toolbar input[type=file]')
    .setInputFiles({ name: 'junk.json', mimeType: 'application/json', buffer: Buffer.from('{not json') });
  await expect(page.getByRole('dialog', { name: 'Could not open the scene' })).toContainText('not valid JSON');
  expect(await currentDoc(page)).toEqual(before);
});

test('a share link opens the same scene in a new page', async ({ page, browser }) => {
  await openEditor(page);
  await page.getByRole('button', { name: 'Torus', exact: true }).click();
  await page.getByRole('button', { name: 'Share', exact: true }).click();
  const url = await page.getByRole('textbox', { name: 'Share link' }).inputValue();
  expect(url).toMatch(/#scene=[A-Za-z0-9_-]+$/);
  const doc = (await currentDoc(page)) as Doc;

  // A fresh context: no autosave, no shared storage; only the link carries the scene.
  const other = await browser.newContext({ viewport: { width: 1440, height: 900 } });
  const page2 = await other.newPage();
  const errors: string[] = [];
  page2.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  await page2.addInitScript(() =>
    localStorage.setItem(
      'sdfgraph:layout',
      JSON.stringify({ viewer: { pixelRatio: 0.5, accumulate: false, adaptiveResolution: false } }),
    ),
  );
  await openEditor(page2, url);
  expect(await currentDoc(page2)).toEqual(doc);
  await expect(page2.getByTestId('node-torus1')).toBeVisible();
  expect(errors).toEqual([]);
  await other.close();
});
