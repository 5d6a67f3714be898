import { currentDoc, expect, openEditor, test } from '../fixtures';

type Doc = {
  nodes: { id: string; kind: string; params: Record<string, unknown> }[];
  edges: { from: { node: string }; to: { node: string } }[];
};

test('a selection becomes a reusable group with exposed params, kept across reloads', async ({ page }) => {
  await openEditor(page);
  await page.getByRole('button', { name: 'New', exact: true }).click();
  for (const t of ['Sphere', 'Twist']) await page.getByRole('button', { name: t, exact: true }).click();
  // Wire the sphere into the twist through a file (wiring by drag is tested in buildScene.spec.ts; here the
  // subject is the group).
  const wired = (await currentDoc(page)) as Doc & { output: string };
  wired.edges = [{ from: { node: 'sphere1', port: 'out' }, to: { node: 'twist1', port: 'shape' } }] as never;
  await page.locator('input[type=file]').setInputFiles({
    name: 'ball.sdfgraph.json',
    mimeType: 'application/json',
    buffer: Buffer.from(JSON.stringify(wired)),
  });
  await expect.poll(async () => ((await currentDoc(page)) as Doc).edges.length).toBe(1);
  await page.locator('.react-flow__pane').click({ position: { x: 5, y: 5 } });

  await page.keyboard.press('ControlOrMeta+a');
  await page.keyboard.press('ControlOrMeta+g');
  const dialog = page.getByRole('dialog', { name: 'Make group' });
  await dialog.getByRole('textbox').fill('Twisted ball');
  await dialog.getByRole('checkbox', { name: 'sphere1 radius' }).check();
  await dialog.getByRole('button', { name: 'Add to library' }).click();
  await expect(dialog).toBeHidden();

  await page.reload();
  await openEditor(page);
  const entry = page.getByRole('button', { name: /^Twisted ball/ });
  await expect(entry).toBeVisible();
  await entry.click();
  // Real nodes were inserted (the document stays valid for the format) and stay wired.
  const doc = (await currentDoc(page)) as Doc;
  expect(
    doc.nodes
      .map((n) => n.kind)
      .filter((k) => k !== 'scene.output')
      .sort(),
  ).toEqual(['domain.twist', 'domain.twist', 'sdf.sphere', 'sdf.sphere']);
  expect(doc.edges.some((e) => e.from.node === 'sphere2' && e.to.node === 'twist2')).toBe(true);
  // The inserted copy is selected and its inspector offers the exposed param.
  const radius = page.getByRole('slider', { name: 'sphere1 radius', exact: true });
  await expect(radius).toBeVisible();
  await page.getByRole('textbox', { name: 'sphere1 radius value' }).fill('0.5');
  await page.getByRole('textbox', { name: 'sphere1 radius value' }).press('Enter');
  expect(((await currentDoc(page)) as Doc).nodes.find((n) => n.id === 'sphere2')!.params.radius).toBe(0.5);
});

test('a failed autosave write is shown, never silent, and offers a file download', async ({ page }) => {
  await page.addInitScript(() => {
    const put = IDBObjectStore.prototype.put;
    IDBObjectStore.prototype.put = function (this: IDBObjectStore, value: unknown, key?: IDBValidKey) {
      if ((window as unknown as { __failWrites?: boolean }).__failWrites)
        throw new DOMException('The quota has been exceeded.', 'QuotaExceededError');
      return put.call(this, value, key);
    };
  });
  await openEditor(page);
  await page.evaluate(() => ((window as unknown as { __failWrites: boolean }).__failWrites = true));
  await page.getByRole('button', { name: 'Cone', exact: true }).click();
  const status = page.getByTestId('save-status');
  await expect(status).toHaveAttribute('data-status', 'error');
  // The explanation and the way out are in the banner under the toolbar.
  const banner = page.getByRole('alert', { name: 'Autosave failed' });
  await expect(banner).toContainText('storage is full');
  const [download] = await Promise.all([
    page.waitForEvent('download'),
    banner.getByRole('button', { name: 'Download scene file' }).click(),
  ]);
  expect(download.suggestedFilename()).toMatch(/\.sdfgraph\.json$/);
  await page.getByRole('tab', { name: /Problems/ }).click();
  await expect(page.getByRole('list', { name: 'Problems' })).toContainText('storage is full');
  // Once writes work again the next change saves and the error goes away.
  await page.evaluate(() => ((window as unknown as { __failWrites: boolean }).__failWrites = false));
  await page.getByRole('button', { name: 'Cone', exact: true }).click();
  await expect(status).toHaveAttribute('data-status', 'saved');
});
