import { compileCount, currentDoc, dragWire, expect, openEditor, test, viewportHash } from '../fixtures';

type Doc = {
  nodes: { id: string; kind: string; params: Record<string, unknown> }[];
  edges: { from: { node: string }; to: { node: string; port: string } }[];
};

test('builds a scene through the UI; a slider changes the image without a recompile; undo restores it exactly', async ({
  page,
}) => {
  await openEditor(page);
  await page.getByRole('button', { name: 'New', exact: true }).click();
  await expect.poll(async () => ((await currentDoc(page)) as Doc).nodes.length).toBe(1);

  for (const title of ['Sphere', 'Box', 'Smooth Union'])
    await page.getByRole('button', { name: title, exact: true }).click();
  await expect(page.getByTestId('node-smoothUnion1')).toBeVisible();
  await page.getByRole('button', { name: 'Frame all' }).click();
  await page.waitForTimeout(400);

  // A refused connection says why: a shape cannot drive the smooth union's float param k.
  await dragWire(page, 'sphere1', 'smoothUnion1', 'k');
  await expect(page.getByRole('alert').filter({ hasText: 'Connection refused' })).toContainText('outputs sdf');

  await dragWire(page, 'sphere1', 'smoothUnion1', 'a');
  await dragWire(page, 'box1', 'smoothUnion1', 'b');
  await dragWire(page, 'smoothUnion1', 'output', 'shape');
  await expect
    .poll(async () =>
      ((await currentDoc(page)) as Doc).edges.map((e) => `${e.from.node}>${e.to.node}.${e.to.port}`).sort(),
    )
    .toEqual(['box1>smoothUnion1.b', 'smoothUnion1>output.shape', 'sphere1>smoothUnion1.a']);

  const before = await viewportHash(page);
  const compiles = await compileCount(page);

  await page.getByTestId('node-sphere1').click();
  const slider = page.getByRole('slider', { name: 'radius', exact: true });
  await expect(slider).toBeVisible();
  const box = (await slider.boundingBox())!;
  // radius spans 0.001..100 on a logarithmic slider: the default 0.65 sits a little right of the
  // middle. Grab the thumb where it is and drag it to the right.
  const t = Number(await slider.inputValue()) / Number(await slider.getAttribute('max'));
  const x = box.x + 8 + t * (box.width - 16);
  const y = box.y + box.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let i = 1; i <= 10; i++) await page.mouse.move(x + i * 1.5, y);
  await page.mouse.up();
  const radius = ((await currentDoc(page)) as Doc).nodes.find((n) => n.id === 'sphere1')!.params.radius as number;
  expect(radius).toBeGreaterThan(0.65);

  const after = await viewportHash(page);
  expect(after).not.toBe(before);
  expect(await compileCount(page)).toBe(compiles);

  // The whole drag is one history entry: one Undo brings back the exact earlier image.
  await page.getByRole('button', { name: 'Undo', exact: true }).click();
  expect(((await currentDoc(page)) as Doc).nodes.find((n) => n.id === 'sphere1')!.params.radius as number).toBe(0.65);
  expect(await viewportHash(page)).toBe(before);
  expect(await compileCount(page)).toBe(compiles);

  await page.getByRole('button', { name: 'Redo', exact: true }).click();
  expect(await viewportHash(page)).toBe(after);
});
