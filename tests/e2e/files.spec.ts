import { readFile } from 'node:fs/promises';
import { CURRENT_VERSION } from '@sdfgraph/graph';
import { compileGraph } from '@sdfgraph/compiler';
import { currentDoc, expect, openEditor, test } from '../fixtures';

type Doc = { name?: string; nodes: { id: string }[] };

test('Save writes the scene file; Open and drag-and-drop read one back', async ({ page }) => {
  await openEditor(page);
  const doc = (await currentDoc(page)) as Doc;
  const [download] = await Promise.all([
    page.waitForEvent('download'),
    page.getByRole('button', { name: 'Save', exact: true }).click(),
  ]);
  expect(download.suggestedFilename()).toMatch(/\.sdfgraph\.json$/);
  const text = await readFile((await download.path())!, 'utf8');
  expect(JSON.parse(text)).toEqual({ ...doc, format: 'sdfgraph', version: CURRENT_VERSION });

  await page.getByRole('button', { name: 'New', exact: true }).click();
  expect(((await currentDoc(page)) as Doc).nodes).toHaveLength(1);

  // Dropping the file onto the window opens it (through parseDocument).
  await page.evaluate((content) => {
    const dt = new DataTransfer();
    dt.items.add(new File([content], 'dropped.sdfgraph.json', { type: 'application/json' }));
    const target = document.querySelector('.sg-app')!;
    target.dispatchEvent(new DragEvent('dragover', { dataTransfer: dt, bubbles: true, cancelable: true }));
    target.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
  }, text);
  await expect.poll(async () => ((await currentDoc(page)) as Doc).nodes.length).toBe(doc.nodes.length);
  expect(await currentDoc(page)).toEqual(doc);
});

test('Download GLSL saves the code of the chosen target', async ({ page }) => {
  await openEditor(page);
  await page.getByRole('combobox', { name: 'Target' }).selectOption('webgl1');
  await page.getByRole('checkbox', { name: 'Bake values' }).check();
  const [download] = await Promise.all([
    page.waitForEvent('download'),
    page.getByRole('button', { name: 'Download GLSL' }).click(),
  ]);
  expect(download.suggestedFilename()).toMatch(/\.webgl1\.frag$/);
  const text = await readFile((await download.path())!, 'utf8');
  expect(text).toBe(compileGraph(await currentDoc(page), { target: 'webgl1', bake: true }).code);
});

test('Export PNG renders the current view at the chosen size', async ({ page }) => {
  await openEditor(page);
  await page.getByRole('button', { name: 'Export PNG' }).click();
  const dialog = page.getByRole('dialog', { name: 'Export PNG' });
  await dialog.getByRole('spinbutton', { name: 'Image width' }).fill('96');
  await dialog.getByRole('spinbutton', { name: 'Image height' }).fill('64');
  await dialog.getByRole('spinbutton', { name: 'Samples per pixel' }).fill('1');
  const [download] = await Promise.all([
    page.waitForEvent('download', { timeout: 60_000 }),
    dialog.getByRole('button', { name: 'Export image' }).click(),
  ]);
  expect(download.suggestedFilename()).toMatch(/-96x64\.png$/);
  const png = await readFile((await download.path())!);
  expect(png.subarray(1, 4).toString()).toBe('PNG');
  expect(png.readUInt32BE(16)).toBe(96);
  expect(png.readUInt32BE(20)).toBe(64);
});

test('nodes copied in one tab paste into another', async ({ context }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  const a = await context.newPage();
  await openEditor(a);
  await a.getByRole('button', { name: 'New', exact: true }).click();
  await a.getByRole('button', { name: 'Link', exact: true }).click();
  await a.getByTestId('node-link1').click();
  await a.keyboard.press('ControlOrMeta+c');
  const b = await context.newPage();
  await openEditor(b);
  await b.getByRole('button', { name: 'New', exact: true }).click();
  await b.getByTestId('graph-canvas').click({ position: { x: 300, y: 300 } });
  await b.keyboard.press('ControlOrMeta+v');
  await expect(b.getByTestId('node-link1')).toBeVisible();
});

test('panel sizes survive a reload', async ({ page }) => {
  await openEditor(page);
  const sep = page.getByRole('separator', { name: 'Resize palette' });
  await sep.focus();
  for (let i = 0; i < 4; i++) await sep.press('Shift+ArrowRight');
  const width = await page.locator('.sg-palette').evaluate((e) => e.getBoundingClientRect().width);
  await page.reload();
  await openEditor(page);
  expect(await page.locator('.sg-palette').evaluate((e) => e.getBoundingClientRect().width)).toBe(width);
});
