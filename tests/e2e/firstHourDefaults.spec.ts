import { currentDoc, dragWire, expect, openEditor, test, viewportHash } from '../fixtures';

type Doc = {
  nodes: { id: string; params: Record<string, unknown> }[];
  edges: { from: { node: string }; to: { node: string; port: string } }[];
};

test('box minus a default sphere draws something new; a sphere that swallows the box is named in a viewport notice', async ({
  page,
}) => {
  await openEditor(page);
  await page.getByRole('button', { name: 'New', exact: true }).click();
  await expect.poll(async () => ((await currentDoc(page)) as Doc).nodes.length).toBe(1);
  await page.waitForTimeout(400);
  const palette = page.getByRole('navigation', { name: 'Node palette' });
  for (const title of ['Box', 'Sphere', 'Subtraction'])
    await palette.getByRole('button', { name: title, exact: true }).click();
  await expect(page.getByTestId('node-subtraction1')).toBeVisible();

  await dragWire(page, 'box1', 'output', 'shape');
  const box = await viewportHash(page);
  await dragWire(page, 'box1', 'subtraction1', 'a');
  await dragWire(page, 'sphere1', 'subtraction1', 'b');
  await dragWire(page, 'subtraction1', 'output', 'shape');
  await expect
    .poll(async () =>
      ((await currentDoc(page)) as Doc).edges.map((e) => `${e.from.node}>${e.to.node}.${e.to.port}`).sort(),
    )
    .toEqual(['box1>subtraction1.a', 'sphere1>subtraction1.b', 'subtraction1>output.shape']);
  // The defaults (sphere radius 0.65, box half size 0.5) leave the box's corners and edges: a new picture, no notice.
  expect(await viewportHash(page)).not.toBe(box);
  await page.waitForTimeout(800);
  await expect(page.getByTestId('result-notice')).toHaveCount(0);

  // The old default radius 1 swallows the box: nothing is drawn, and the viewport says why.
  await page.getByTestId('node-sphere1').click();
  const entry = page.getByRole('textbox', { name: 'radius value' });
  await entry.fill('1');
  await entry.press('Enter');
  const notice = page.getByRole('status', { name: 'Scene notice' });
  await expect(notice).toContainText('Nothing is drawn.');
  await expect(notice).toContainText('"Box" lies entirely inside "Sphere", so subtracting "Sphere" removes all of it.');
  await page.screenshot({ path: test.info().outputPath('notice.png') });
  // The notice never takes the pointer: a drag on the view still reaches the canvas under it.
  expect(await notice.evaluate((el) => getComputedStyle(el).pointerEvents)).toBe('none');

  await entry.fill('0.65');
  await entry.press('Enter');
  await expect(notice).toHaveCount(0);
});
