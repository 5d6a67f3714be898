import type { Page } from '@playwright/test';
import { compileCount, currentDoc, expect, openEditor, test, viewportHash } from '../fixtures';

type Doc = {
  lights?: { type: string; position?: number[]; color: number[] }[];
  nodes: { id: string; params: Record<string, unknown> }[];
};

const at = (x: number, y: number) => ({ x, y });

/** A matte white sphere over a ground plane, lit physically by the render options' single light. */
const SCENE = {
  format: 'sdfgraph',
  version: 2,
  name: 'Lit sphere',
  camera: { eye: [0, 0.4, 4], target: [0, 0, 0], fov: 45 },
  render: { lighting: 'pbr', fogDensity: 0, aoStrength: 0, reflectionBounces: 0 },
  nodes: [
    { id: 'ball', kind: 'sdf.sphere', params: { radius: 0.8 }, position: at(0, 0) },
    {
      id: 'paint',
      kind: 'mat.material',
      params: {
        color: [0.8, 0.8, 0.8],
        reflectivity: 0,
        roughness: 0.6,
        metalness: 0,
        emission: [0, 0, 0],
        emissionStrength: 0,
      },
      position: at(200, 0),
    },
    { id: 'output', kind: 'scene.output', params: {}, position: at(400, 0) },
  ],
  edges: [
    { from: { node: 'ball', port: 'out' }, to: { node: 'paint', port: 'shape' } },
    { from: { node: 'paint', port: 'out' }, to: { node: 'output', port: 'shape' } },
  ],
  output: 'output',
};

async function openScene(page: Page, scene: object) {
  await page.locator('.sg-toolbar input[type=file]').setInputFiles({
    name: 'scene.sdfgraph.json',
    mimeType: 'application/json',
    buffer: Buffer.from(JSON.stringify(scene)),
  });
  await expect.poll(async () => ((await currentDoc(page)) as { name?: string }).name).toBe('Lit sphere');
}

/** Mean rgb of the sphere's right side (from the viewer), once everything pending is drawn. */
async function rightSide(page: Page): Promise<number[]> {
  await viewportHash(page);
  return page.evaluate(() => {
    type R = { readPixels(): { width: number; height: number; data: Uint8Array } };
    const { width, height, data } = (
      window as unknown as { __sdfgraph: { renderer: R } }
    ).__sdfgraph.renderer.readPixels();
    const sum = [0, 0, 0];
    let n = 0;
    for (let y = Math.floor(height * 0.45); y < Math.floor(height * 0.55); y++)
      for (let x = Math.floor(width * 0.56); x < Math.floor(width * 0.6); x++) {
        const i = 4 * (y * width + x);
        for (let c = 0; c < 3; c++) sum[c] += data[i + c];
        n++;
      }
    return sum.map((s) => s / n);
  });
}

const lights = async (page: Page) => ((await currentDoc(page)) as Doc).lights;

test('the Lights tab adds a red point light that reddens the lit side, edits it without recompiling, and removes it', async ({
  page,
}) => {
  await openEditor(page);
  await openScene(page, SCENE);
  await page.getByRole('tab', { name: 'Lights' }).click();
  await expect(page.getByText('This scene is lit by the single light of its Render options')).toBeVisible();
  const before = await rightSide(page);

  await page.getByRole('button', { name: 'Add light' }).click();
  await expect.poll(async () => (await lights(page))?.map((l) => l.type)).toEqual(['directional', 'point']);
  await page.getByLabel('Light 2 color hex').fill('#ff0000');
  await page.getByLabel('Light 2 color hex').press('Enter');
  for (const [axis, v] of [
    ['x', '1.5'],
    ['y', '0.3'],
    ['z', '1.5'],
  ])
    await page.getByLabel(`Light 2 position ${axis}`).fill(v);
  await page.getByLabel('Light 2 position z').press('Enter');
  await expect
    .poll(async () => (await lights(page))?.[1])
    .toMatchObject({ position: [1.5, 0.3, 1.5], color: [1, 0, 0] });
  const red = await rightSide(page);
  // Red light only: the red channel rises, green and blue stay (lights add up).
  expect(red[0] - before[0]).toBeGreaterThan(20);
  expect(Math.abs(red[1] - before[1])).toBeLessThan(3);
  expect(Math.abs(red[2] - before[2])).toBeLessThan(3);

  // A value (intensity) is a uniform: a new picture, no new program.
  const compiles = await compileCount(page);
  await page.getByLabel('Light 2 intensity value').fill('0.5');
  await page.getByLabel('Light 2 intensity value').press('Enter');
  const dimmer = await rightSide(page);
  expect(dimmer[0]).toBeLessThan(red[0] - 10);
  expect(dimmer[0]).toBeGreaterThan(before[0]);
  await page.getByTestId('viewport-canvas').screenshot({ path: test.info().outputPath('red-point-light.png') });
  expect(await compileCount(page)).toBe(compiles);

  // Its handle sits over the viewport; dragging it left moves the light towards -x in the view plane.
  const handle = page.getByRole('button', { name: 'Move light 2 (point light)' });
  await expect(handle).toBeVisible();
  const box = (await handle.boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 - 60, box.y + box.height / 2, { steps: 4 });
  await page.mouse.up();
  await expect.poll(async () => (await lights(page))?.[1].position?.[0] ?? 9).toBeLessThan(1.3);

  await page.getByRole('button', { name: 'Remove light 2' }).click();
  await expect.poll(async () => (await lights(page))?.length).toBe(1);
  await page.getByRole('button', { name: 'Remove light 1' }).click();
  await expect.poll(async () => lights(page)).toBeUndefined();
  // Back to the render options' light: the picture it started with.
  const after = await rightSide(page);
  after.forEach((c, i) => expect(Math.abs(c - before[i])).toBeLessThan(1.5));
});

test('a scene holds at most four lights, and the material inspector edits roughness without recompiling', async ({
  page,
}) => {
  await openEditor(page);
  await openScene(page, SCENE);
  await page.getByRole('tab', { name: 'Lights' }).click();
  for (let i = 0; i < 3; i++) await page.getByRole('button', { name: 'Add light' }).click();
  await expect.poll(async () => (await lights(page))?.length).toBe(4);
  await expect(page.getByRole('button', { name: 'Add light' })).toBeDisabled();
  await expect(page.getByText('A scene holds at most 4 lights.')).toBeVisible();

  await page.evaluate(() =>
    (window as unknown as { __sdfgraph: { store: { getState(): { select(ids: string[]): void } } } }).__sdfgraph.store
      .getState()
      .select(['paint']),
  );
  await page.getByRole('tab', { name: 'Inspector' }).click();
  await viewportHash(page);
  const compiles = await compileCount(page);
  await page.getByLabel('roughness value').fill('0.1');
  await page.getByLabel('roughness value').press('Enter');
  await expect.poll(async () => ((await currentDoc(page)) as Doc).nodes[1].params.roughness).toBe(0.1);
  await expect(page.getByLabel('metalness value')).toBeVisible();
  await expect(page.getByLabel('emissionStrength value')).toBeVisible();
  await viewportHash(page);
  expect(await compileCount(page)).toBe(compiles);
});
