import { readFile } from 'node:fs/promises';
import type { Page } from '@playwright/test';
import { compileCount, currentDoc, expect, openEditor, test, viewportHash } from '../fixtures';

type Node = { id: string; kind: string; params: Record<string, unknown>; position: { x: number; y: number } };
type Doc = {
  nodes: Node[];
  edges: { from: { node: string; port: string }; to: { node: string; port: string } }[];
  definitions?: { id: string; name: string; params: { name: string }[]; graph: { nodes: Node[] } }[];
};

const at = (x: number, y: number) => ({ x, y });

/** A scene with definition "ball" (a sphere of radius 0.35) used twice, side by side. */
function twoBalls() {
  return {
    format: 'sdfgraph',
    version: 2,
    name: 'Two balls',
    camera: { eye: [0, 0.4, 4], target: [0, 0, 0], fov: 45 },
    definitions: [
      {
        id: 'ball',
        name: 'Ball',
        params: [],
        shapes: [],
        graph: {
          nodes: [
            { id: 'sphere1', kind: 'sdf.sphere', params: { radius: 0.35 }, position: at(0, 0) },
            { id: 'defOut', kind: 'def.output', params: {}, position: at(260, 0) },
          ],
          edges: [{ from: { node: 'sphere1', port: 'out' }, to: { node: 'defOut', port: 'shape' } }],
          output: 'defOut',
        },
      },
    ],
    nodes: [
      { id: 'ball1', kind: 'def.ball', params: {}, position: at(0, 0) },
      { id: 'ball2', kind: 'def.ball', params: {}, position: at(0, 160) },
      { id: 'left', kind: 'domain.translate', params: { offset: [-0.9, 0, 0] }, position: at(220, 0) },
      { id: 'right', kind: 'domain.translate', params: { offset: [0.9, 0, 0] }, position: at(220, 160) },
      { id: 'union1', kind: 'op.union', params: {}, position: at(460, 80) },
      { id: 'output', kind: 'scene.output', params: {}, position: at(680, 80) },
    ],
    edges: [
      { from: { node: 'ball1', port: 'out' }, to: { node: 'left', port: 'shape' } },
      { from: { node: 'ball2', port: 'out' }, to: { node: 'right', port: 'shape' } },
      { from: { node: 'left', port: 'out' }, to: { node: 'union1', port: 'a' } },
      { from: { node: 'right', port: 'out' }, to: { node: 'union1', port: 'b' } },
      { from: { node: 'union1', port: 'out' }, to: { node: 'output', port: 'shape' } },
    ],
    output: 'output',
  };
}

async function openScene(page: Page, scene: object, name = 'scene.sdfgraph.json') {
  await page
    .locator('.sg-toolbar input[type=file]')
    .setInputFiles({ name, mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(scene)) });
}

/**
 * Waits for the viewport to draw everything pending, then counts the pixels of the left and right
 * halves that differ from the top-left corner's colour (the background there): how much of each
 * ball the picture shows.
 */
async function ballPixels(page: Page): Promise<{ left: number; right: number }> {
  return page.evaluate(async () => {
    type R = { needsFrame(): boolean; readPixels(): { width: number; height: number; data: Uint8Array } };
    const w = window as unknown as {
      __sdfgraph: { renderer: R; editor: { live: { state: { getState(): { pending: boolean } } } } };
    };
    const frame = () => new Promise((r) => requestAnimationFrame(r));
    for (let i = 0; i < 600; i++) {
      await frame();
      if (!w.__sdfgraph.editor.live.state.getState().pending && !w.__sdfgraph.renderer.needsFrame()) break;
    }
    await frame();
    const { width, height, data } = w.__sdfgraph.renderer.readPixels();
    const bg = [data[0], data[1], data[2]];
    let left = 0;
    let right = 0;
    // Only the middle band of rows: the balls sit there, the ground does not.
    for (let y = Math.floor(height * 0.3); y < Math.floor(height * 0.7); y++)
      for (let x = 0; x < width; x++) {
        const i = 4 * (y * width + x);
        const d = Math.abs(data[i] - bg[0]) + Math.abs(data[i + 1] - bg[1]) + Math.abs(data[i + 2] - bg[2]);
        if (d > 24) {
          if (x < width / 2) left++;
          else right++;
        }
      }
    return { left, right };
  });
}

test('a selection becomes a definition with one instance; its exposed param is a slider', async ({ page }) => {
  await openEditor(page);
  await page.getByRole('button', { name: 'New', exact: true }).click();
  await openScene(page, {
    format: 'sdfgraph',
    version: 2,
    name: 'Lifted ball',
    nodes: [
      { id: 'sphere1', kind: 'sdf.sphere', params: { radius: 0.6 }, position: at(0, 0) },
      { id: 'lift', kind: 'domain.translate', params: { offset: [0, 0.2, 0] }, position: at(220, 0) },
      { id: 'output', kind: 'scene.output', params: {}, position: at(460, 0) },
    ],
    edges: [
      { from: { node: 'sphere1', port: 'out' }, to: { node: 'lift', port: 'shape' } },
      { from: { node: 'lift', port: 'out' }, to: { node: 'output', port: 'shape' } },
    ],
    output: 'output',
  });
  await expect.poll(async () => ((await currentDoc(page)) as Doc).nodes.length).toBe(3);
  await page.locator('.react-flow__pane').click({ position: { x: 5, y: 5 } });
  await page.keyboard.press('ControlOrMeta+a');
  await page.keyboard.press('ControlOrMeta+g');
  const dialog = page.getByRole('dialog', { name: 'Make definition' });
  await dialog.getByRole('textbox').first().fill('Lifted ball');
  await dialog.getByRole('checkbox', { name: 'sphere1 radius' }).check();
  await dialog.getByRole('button', { name: 'Make definition' }).click();
  await expect(dialog).toBeHidden();

  const doc = (await currentDoc(page)) as Doc;
  expect(doc.definitions!.map((d) => [d.id, d.name, d.params.map((p) => p.name)])).toEqual([
    ['liftedBall', 'Lifted ball', ['radius']],
  ]);
  expect(doc.nodes.map((n) => n.kind).sort()).toEqual(['def.liftedBall', 'scene.output']);
  const instance = doc.nodes.find((n) => n.kind === 'def.liftedBall')!;
  expect(instance.params).toEqual({ radius: 0.6 });
  await expect(page.locator('.react-flow__node')).toHaveCount(2);
  await expect(page.getByRole('button', { name: /^Lifted ball/ })).toBeVisible();

  // The instance is selected; its exposed param is edited like a built-in one, without a recompile.
  // First let the compile that making the definition started finish (past the 150 ms debounce), so
  // the count below is the one the slider edit must leave unchanged.
  await page.waitForTimeout(400);
  await viewportHash(page);
  const compiles = await compileCount(page);
  await page.getByRole('textbox', { name: 'radius value' }).fill('0.4');
  await page.getByRole('textbox', { name: 'radius value' }).press('Enter');
  const after = (await currentDoc(page)) as Doc;
  expect(after.nodes.find((n) => n.id === instance.id)!.params.radius).toBe(0.4);
  // Longer than the live view's compile debounce (150 ms): a structure change would have compiled by now.
  await page.waitForTimeout(400);
  expect(await compileCount(page)).toBe(compiles);
  await viewportHash(page);
  await page.screenshot({ path: test.info().outputPath('made.png') });
});

test('an instance opens its definition; an edit inside changes every instance in the viewport', async ({ page }) => {
  await openEditor(page);
  await openScene(page, twoBalls());
  await expect(page.getByTestId('node-ball2')).toBeVisible();
  const before = await ballPixels(page);
  // Both balls are drawn, about the same size.
  expect(before.left).toBeGreaterThan(200);
  expect(Math.abs(before.left - before.right)).toBeLessThan(before.left * 0.2);

  await page.getByTestId('node-ball1').dblclick();
  const crumbs = page.getByRole('navigation', { name: 'Breadcrumbs' });
  await expect(crumbs).toContainText('Scene›Ball');
  await expect(page.getByTestId('node-sphere1')).toBeVisible();
  await expect(page.getByTestId('node-ball1')).toHaveCount(0);
  await page.screenshot({ path: test.info().outputPath('inside.png') });

  await page.getByTestId('node-sphere1').click();
  await page.getByRole('textbox', { name: 'radius value' }).fill('0.6');
  await page.getByRole('textbox', { name: 'radius value' }).press('Enter');
  const doc = (await currentDoc(page)) as Doc;
  expect(doc.definitions![0].graph.nodes.find((n) => n.id === 'sphere1')!.params.radius).toBe(0.6);
  // The viewport still shows the whole scene, with both balls grown.
  const after = await ballPixels(page);
  expect(after.left).toBeGreaterThan(before.left * 1.8);
  expect(after.right).toBeGreaterThan(before.right * 1.8);
  await page.screenshot({ path: test.info().outputPath('grown.png') });

  // Undo inside the definition, redo, then back up through the breadcrumbs.
  await page.locator('.react-flow__pane').click({ position: { x: 5, y: 5 } });
  await page.keyboard.press('ControlOrMeta+z');
  expect(((await currentDoc(page)) as Doc).definitions![0].graph.nodes[0].params.radius).toBe(0.35);
  await page.keyboard.press('ControlOrMeta+Shift+z');
  await crumbs.getByRole('button', { name: 'Scene' }).click();
  await expect(crumbs).toHaveCount(0);
  await expect(page.getByTestId('node-ball2')).toBeVisible();
  // Escape goes up a level too.
  await page.getByTestId('node-ball2').dblclick();
  await expect(crumbs).toBeVisible();
  await page.locator('.react-flow__pane').click({ position: { x: 5, y: 5 } });
  await page.keyboard.press('Escape');
  await expect(crumbs).toHaveCount(0);

  // A definition in use cannot be deleted; Inline turns an instance back into nodes.
  await page.getByRole('button', { name: 'Delete definition Ball' }).click();
  await expect(page.getByText(/“Ball” is still used by 2 instances in the scene \(ball1, ball2\)/)).toBeVisible();
  await page.getByTestId('node-ball1').click();
  await page.getByRole('button', { name: 'Inline', exact: true }).click();
  const inlined = (await currentDoc(page)) as Doc;
  expect(
    inlined.nodes
      .map((n) => n.kind)
      .filter((k) => k === 'sdf.sphere' || k.startsWith('def.'))
      .sort(),
  ).toEqual(['def.ball', 'sdf.sphere']);
  // The picture stays the same.
  expect(await ballPixels(page)).toEqual(after);
});

test('saved files, share links and the library keep definitions', async ({ page, browser }) => {
  await openEditor(page);
  await openScene(page, twoBalls());
  await expect(page.getByTestId('node-ball2')).toBeVisible();
  const doc = (await currentDoc(page)) as Doc;

  const [download] = await Promise.all([
    page.waitForEvent('download'),
    page.getByRole('button', { name: 'Save', exact: true }).click(),
  ]);
  const saved = JSON.parse(await readFile((await download.path())!, 'utf8'));
  expect(saved.definitions).toEqual(doc.definitions);

  await page.getByRole('button', { name: 'Share', exact: true }).click();
  const url = await page.getByRole('textbox', { name: 'Share link' }).inputValue();
  await page.keyboard.press('Escape');
  const other = await browser.newContext({ viewport: { width: 1440, height: 900 } });
  const page2 = await other.newPage();
  await openEditor(page2, url);
  expect(((await currentDoc(page2)) as Doc).definitions).toEqual(doc.definitions);
  await other.close();

  // Kept in the library, it is there after a reload, in a new scene.
  await page.getByRole('button', { name: 'Save Ball to library' }).click();
  await expect(page.getByText('Saved “Ball” to your library')).toBeVisible();
  await page.reload();
  await openEditor(page);
  await page.getByRole('button', { name: 'New', exact: true }).click();
  expect(((await currentDoc(page)) as Doc).definitions ?? []).toEqual([]);
  await page.getByRole('button', { name: /^Ball\s*my library/ }).click();
  const fresh = (await currentDoc(page)) as Doc;
  expect(fresh.definitions).toEqual(doc.definitions);
  expect(fresh.nodes.map((n) => n.kind)).toContain('def.ball');
});

test('a definition exports to a file and imports from one; a bad file changes nothing', async ({ page }) => {
  await openEditor(page);
  await openScene(page, twoBalls());
  await expect(page.getByTestId('node-ball2')).toBeVisible();
  const [download] = await Promise.all([
    page.waitForEvent('download'),
    page.getByRole('button', { name: 'Export Ball' }).click(),
  ]);
  expect(download.suggestedFilename()).toBe('ball.sdfdef.json');
  const text = await readFile((await download.path())!, 'utf8');

  await page.getByRole('button', { name: 'New', exact: true }).click();
  const input = page.getByLabel('Import definition file');
  const bad = JSON.parse(text);
  bad.definitions[0].graph.nodes[0].params.radius = -1;
  await input.setInputFiles({
    name: 'bad.sdfdef.json',
    mimeType: 'application/json',
    buffer: Buffer.from(JSON.stringify(bad)),
  });
  await expect(
    page.getByText(/^bad\.sdfdef\.json: error: definitions\[0\]\.graph\.nodes\[0\]\.params\.radius/),
  ).toBeVisible();
  expect(((await currentDoc(page)) as Doc).definitions ?? []).toEqual([]);

  await input.setInputFiles({ name: 'ball.sdfdef.json', mimeType: 'application/json', buffer: Buffer.from(text) });
  await expect(page.getByText('Imported the definition “Ball”')).toBeVisible();
  expect(((await currentDoc(page)) as Doc).definitions!.map((d) => d.name)).toEqual(['Ball']);
  await page.getByRole('button', { name: /^Ball\s*in this scene/ }).click();
  expect(((await currentDoc(page)) as Doc).nodes.map((n) => n.kind)).toContain('def.ball');
});
