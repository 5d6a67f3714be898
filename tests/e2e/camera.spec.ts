import type { Page } from '@playwright/test';
import { currentDoc, expect, openEditor, test } from '../fixtures';

type V3 = [number, number, number];
type Camera = { eye: V3; target: V3; up: V3; fov: number };
type W = {
  __sdfgraph: {
    renderer: { getCamera(): Camera; getGround(): { normal: V3; offset: number } | null };
    store: { getState(): { setCamera(c: Camera): string | null } };
  };
};

const camera = (page: Page) => page.evaluate(() => (window as unknown as W).__sdfgraph.renderer.getCamera());
const dist = (c: Camera) => Math.hypot(...c.eye.map((e, i) => e - c.target[i]));

/** Drags across the viewport from its centre by (dx, dy) pixels, with real pointer moves. */
async function drag(page: Page, dx: number, dy: number): Promise<void> {
  const b = (await page.getByTestId('viewport-canvas').boundingBox())!;
  const x = b.x + b.width / 2;
  const y = b.y + b.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + dx, y + dy, { steps: 10 });
  await page.mouse.up();
}

/** The vertical part of the image's right axis: 0 for a level horizon (the template's basis: right = normalize(fw x up)). */
function horizonTilt(c: Camera): number {
  const fw = c.target.map((t, i) => t - c.eye[i]);
  const right = [
    fw[1] * c.up[2] - fw[2] * c.up[1],
    fw[2] * c.up[0] - fw[0] * c.up[2],
    fw[0] * c.up[1] - fw[1] * c.up[0],
  ];
  return right[1] / Math.hypot(...right);
}

test('the default turntable keeps the horizon level and the camera above the ground; saved views open as saved; the trackball stays available', async ({
  page,
}) => {
  await openEditor(page);
  // The first-visit scene opens with its saved camera, exactly.
  const saved = ((await currentDoc(page)) as { camera: Camera }).camera;
  expect(await camera(page)).toEqual({ up: [0, 1, 0], fov: 45, ...saved });
  // Its ground plane is what the camera stays above.
  const ground = (await page.evaluate(() => (window as unknown as W).__sdfgraph.renderer.getGround()))!;
  expect(ground.normal).toEqual([0, 1, 0]);
  const floor = ground.offset;
  await expect(page.getByRole('combobox', { name: 'Camera controls' })).toHaveValue('turntable');

  const before = await camera(page);
  await drag(page, 40, 0);
  const side = await camera(page);
  expect(side.eye).not.toEqual(before.eye);
  expect(side.up).toEqual([0, 1, 0]);
  expect(Math.abs(horizonTilt(side))).toBeLessThan(1e-9);
  // A sideways drag turns about world Y: same height, same distance.
  expect(side.eye[1]).toBeCloseTo(before.eye[1], 6);
  expect(dist(side)).toBeCloseTo(dist(before), 6);

  // Dragging up lowers the eye; 300 px is far more than it takes to reach the ground.
  await drag(page, 0, -300);
  const low = await camera(page);
  expect(low.eye[1]).toBeGreaterThanOrEqual(floor + 0.02 * dist(low) - 1e-6);
  // It stopped at the ground (at the margin, 2 % of the distance), not somewhere above.
  expect(low.eye[1]).toBeLessThan(floor + 0.03 * dist(low));
  expect(low.up).toEqual([0, 1, 0]);
  // And down over the top: stops short of the pole, never upside down.
  await drag(page, 0, 300);
  await drag(page, 0, 300);
  const high = await camera(page);
  expect(high.eye[1] - high.target[1]).toBeLessThan(dist(high));
  expect(high.eye[1]).toBeGreaterThan(high.target[1]);
  expect(Math.abs(horizonTilt(high))).toBeLessThan(1e-9);

  // A saved view with a rolled up vector opens as saved: views set from the file are never levelled.
  const rolled: Camera = { eye: [0, 1, 6], target: [0, 0, 0], up: [0.2, 0.98, 0], fov: 40 };
  await page.evaluate((c) => (window as unknown as W).__sdfgraph.store.getState().setCamera(c), rolled);
  await expect.poll(() => camera(page)).toEqual(rolled);

  // The paper's trackball stays one choice away, kept in this browser, and is free: it rolls.
  await page.getByRole('combobox', { name: 'Camera controls' }).selectOption('trackball');
  await expect
    .poll(() => page.evaluate(() => JSON.parse(localStorage.getItem('sdfgraph:layout') ?? '{}').viewer?.controls))
    .toBe('trackball');
  await page.evaluate((c) => (window as unknown as W).__sdfgraph.store.getState().setCamera(c), saved);
  await expect.poll(() => camera(page)).toEqual({ up: [0, 1, 0], fov: 45, ...saved });
  await drag(page, 40, 0);
  await expect.poll(async () => Math.abs(horizonTilt(await camera(page)))).toBeGreaterThan(0.01);
});
