import type { Page } from '@playwright/test';
import { compileCount, currentDoc, expect, openEditor, test, viewportHash } from '../fixtures';

/** A sphere alone in view: small, so SwiftShader draws it quickly. */
const SCENE = {
  format: 'sdfgraph',
  version: 2,
  nodes: [
    { id: 'ball', kind: 'sdf.sphere', params: { radius: 0.5 }, position: { x: 0, y: 0 } },
    { id: 'out', kind: 'scene.output', params: {}, position: { x: 260, y: 0 } },
  ],
  edges: [{ from: { node: 'ball', port: 'out' }, to: { node: 'out', port: 'shape' } }],
  output: 'out',
  camera: { eye: [0, 0, 4], target: [0, 0, 0], fov: 45 },
};

type Key = { t: number; value: unknown; ease?: string };
type Doc = { animation?: { duration: number; tracks: { target: unknown; keys: Key[] }[] } };
type W = {
  __sdfgraph: {
    store: { getState(): { replaceDocument(d: unknown): void; select(ids: string[]): void } };
    renderer: { getTime(): number; doc: { nodes: { params: { radius: number } }[] } };
    editor: { live: { compileNow(): void } };
  };
};

const tracks = async (page: Page) => ((await currentDoc(page)) as Doc).animation?.tracks ?? [];

/** The sphere's radius in the renderer's uniforms now. */
const shownRadius = (page: Page) =>
  page.evaluate(() => (window as unknown as W).__sdfgraph.renderer.doc.nodes[0].params.radius);

test('timeline: keys from the inspector and the camera, ease, move, delete, undo; playing changes pixels without compiling', async ({
  page,
}) => {
  await openEditor(page);
  await page.evaluate((doc) => {
    const h = (window as unknown as W).__sdfgraph;
    h.store.getState().replaceDocument(doc);
    h.editor.live.compileNow();
    h.store.getState().select(['ball']);
  }, SCENE);
  await page.getByRole('tab', { name: 'Timeline' }).click();
  const timeline = page.getByRole('region', { name: 'Timeline' });
  await expect(timeline.getByText('No keys yet.')).toBeVisible();

  // A key at 0 s from the inspector's key button; at 2 s, editing the animated param keys it there.
  await page.getByRole('button', { name: 'Key radius' }).click();
  await timeline.getByLabel('Playhead').fill('2');
  await timeline.getByLabel('Playhead').press('Enter');
  await page.getByLabel('radius value').fill('1.2');
  await page.getByLabel('radius value').press('Enter');
  expect((await tracks(page))[0]).toEqual({
    target: { node: 'ball', param: 'radius' },
    keys: [
      { t: 0, value: 0.5 },
      { t: 2, value: 1.2 },
    ],
  });
  await expect(page.getByRole('button', { name: 'Key radius' })).toHaveAttribute('aria-pressed', 'true');

  // The camera: eye, target and fov keyed at the playhead from the view.
  await timeline.getByRole('button', { name: 'Key camera' }).click();
  expect((await tracks(page)).map((t) => t.target)).toEqual([
    { node: 'ball', param: 'radius' },
    { camera: 'eye' },
    { camera: 'target' },
    { camera: 'fov' },
  ]);

  // Select the first key, make it smooth, move it, delete a camera key; undo brings that back.
  await timeline.getByRole('button', { name: 'Key at 0.00 s on ball.radius' }).click();
  await timeline.getByLabel('Key ease').selectOption('smooth');
  expect((await tracks(page))[0].keys[0]).toEqual({ t: 0, value: 0.5, ease: 'smooth' });
  await timeline.getByLabel('Key time').fill('0.5');
  await timeline.getByLabel('Key time').press('Enter');
  expect((await tracks(page))[0].keys.map((k) => k.t)).toEqual([0.5, 2]);
  await timeline.getByRole('button', { name: 'Key at 2.00 s on camera.fov' }).press('Delete');
  expect((await tracks(page)).length).toBe(3);
  await page.keyboard.press('Control+z');
  expect((await tracks(page)).length).toBe(4);

  // Drag the radius key at 2 s three quarters of the way along its lane (3 s of 4), with real pointer moves;
  // a loop from 0.5 s.
  const marker = timeline.getByRole('button', { name: 'Key at 2.00 s on ball.radius' });
  const lane = (await marker.locator('..').boundingBox())!;
  const from = (await marker.boundingBox())!;
  await page.mouse.move(from.x + from.width / 2, from.y + from.height / 2);
  await page.mouse.down();
  await page.mouse.move(lane.x + lane.width * 0.75, from.y + from.height / 2, { steps: 8 });
  await page.mouse.up();
  const dragged = (await tracks(page))[0].keys[1].t;
  expect(Math.abs(dragged - 3)).toBeLessThan(0.05);
  await timeline.getByLabel('Key time').fill('2');
  await timeline.getByLabel('Key time').press('Enter');
  await timeline.getByLabel('Loop start').fill('0.5');
  await timeline.getByLabel('Loop start').press('Enter');
  expect(((await currentDoc(page)) as { animation: { loop: number[] } }).animation.loop).toEqual([0.5, 4]);

  // Scrubbing sets the Time nodes' time and the animated values: 1.25 s is halfway through the smooth segment.
  await timeline.getByLabel('Scrub timeline').fill('1.25');
  await expect.poll(() => page.evaluate(() => (window as unknown as W).__sdfgraph.renderer.getTime())).toBe(1.25);
  expect(await shownRadius(page)).toBeCloseTo(0.85, 9);
  // The node card shows the value at the playhead too, as the inspector does (its stored value is 0.5).
  const cardRadius = page.getByTestId('node-ball').locator('.sg-row', { hasText: 'radius' }).locator('.sg-row-value');
  await expect(cardRadius).toHaveText('0.85');
  const scrubbed = await viewportHash(page);
  await timeline.getByLabel('Scrub timeline').fill('0.5');
  expect(await shownRadius(page)).toBe(0.5);
  await expect(cardRadius).toHaveText('0.50');
  expect(await viewportHash(page)).not.toBe(scrubbed);

  // Playing: the uniforms change frame by frame and so does the picture; the shader does not.
  const compiles = await compileCount(page);
  const before = await viewportHash(page);
  await timeline.getByRole('button', { name: 'Play animation' }).click();
  await expect.poll(() => shownRadius(page), { timeout: 20_000 }).toBeGreaterThan(0.6);
  await timeline.getByRole('button', { name: 'Pause animation' }).click();
  expect(await viewportHash(page)).not.toBe(before);
  expect(await compileCount(page)).toBe(compiles);
  await timeline.screenshot({ path: test.info().outputPath('timeline.png') });
});
