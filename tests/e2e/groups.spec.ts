import { currentDoc, expect, openEditor, test } from '../fixtures';

type Doc = {
  nodes: { id: string; kind: string; params: Record<string, unknown> }[];
  edges: { from: { node: string }; to: { node: string } }[];
};

test('groups saved before definitions existed stay in the library and still insert their nodes', async ({ page }) => {
  await openEditor(page);
  await page.getByRole('button', { name: 'New', exact: true }).click();
  // A group as the editor saved them before Make group made definitions: a fragment with exposed params.
  await page.evaluate(async () => {
    type Lib = { add(g: unknown): Promise<void> };
    const lib = (window as unknown as { __sdfgraph: { editor: { library: Lib } } }).__sdfgraph.editor.library;
    await lib.add({
      id: 'gold',
      name: 'Twisted ball',
      createdAt: 1,
      exposed: [{ node: 'sphere1', param: 'radius', label: 'sphere1 radius' }],
      fragment: {
        format: 'sdfgraph-fragment',
        version: 1,
        nodes: [
          { id: 'sphere1', kind: 'sdf.sphere', params: { radius: 1 }, position: { x: 0, y: 0 } },
          { id: 'twist1', kind: 'domain.twist', params: { k: 1, extent: 0 }, position: { x: 200, y: 0 } },
        ],
        edges: [{ from: { node: 'sphere1', port: 'out' }, to: { node: 'twist1', port: 'shape' } }],
      },
    });
  });

  await page.reload();
  await openEditor(page);
  const entry = page.getByRole('button', { name: /^Twisted ball\s*saved group/ });
  await expect(entry).toBeVisible();
  await entry.click();
  // Real nodes are inserted, wired as saved.
  const doc = (await currentDoc(page)) as Doc;
  expect(
    doc.nodes
      .map((n) => n.kind)
      .filter((k) => k !== 'scene.output')
      .sort(),
  ).toEqual(['domain.twist', 'sdf.sphere']);
  expect(doc.edges.some((e) => e.from.node === 'sphere1' && e.to.node === 'twist1')).toBe(true);
  // The inserted copy is selected and its inspector offers the exposed param.
  await page.getByRole('textbox', { name: 'sphere1 radius value' }).fill('0.5');
  await page.getByRole('textbox', { name: 'sphere1 radius value' }).press('Enter');
  expect(((await currentDoc(page)) as Doc).nodes.find((n) => n.id === 'sphere1')!.params.radius).toBe(0.5);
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
