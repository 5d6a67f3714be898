import { readFileSync } from 'node:fs';
import { readFile } from 'node:fs/promises';
import type { Page } from '@playwright/test';
import { PNG } from 'pngjs';
import { currentDoc, expect, openEditor, test } from '../fixtures';
import { decodeFrames, objectCentre, videoFacts } from '../support/video';

/**
 * Export video: the scene's sphere is keyframed from x = -1.2 at 0 s to x = 1.2 at 2 s and lifted by
 * a Time node (speed 0.5) from y = 0 to y = 1; the exported file must hold every frame at its fixed
 * time, whatever the speed of SwiftShader on a loaded machine.
 */

const SCENE = readFileSync('tests/fixtures/video/sliding-sphere.sdfgraph.json', 'utf8');

/** Opens the editor with the fixture scene (dropped onto the window, as a user would) and the dialog. */
async function openDialog(page: Page) {
  await openEditor(page);
  await page.evaluate((content) => {
    const dt = new DataTransfer();
    dt.items.add(new File([content], 'sliding-sphere.sdfgraph.json', { type: 'application/json' }));
    const target = document.querySelector('.sg-app')!;
    target.dispatchEvent(new DragEvent('dragover', { dataTransfer: dt, bubbles: true, cancelable: true }));
    target.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
  }, SCENE);
  await expect.poll(async () => ((await currentDoc(page)) as { name?: string }).name).toBe('Sliding sphere');
  await page.getByRole('button', { name: 'Export video' }).click();
  const dialog = page.getByRole('dialog', { name: 'Export video' });
  // The encoders are known once the export module has loaded: the button enables then.
  await expect(dialog.getByRole('button', { name: 'Export video' })).toBeEnabled();
  return dialog;
}

test('Export video writes a WebM of every frame at i / fps, frames following the animation, while the page answers', async ({
  page,
  context,
  baseURL,
}) => {
  test.setTimeout(480_000);
  const dialog = await openDialog(page);
  // The animation's duration is the default end.
  await expect(dialog.getByLabel('End time (s)')).toHaveValue('2');
  await dialog.getByLabel('Video format').selectOption('webm');
  await dialog.getByLabel('Frames per second').fill('6');
  await dialog.getByLabel('Video width').fill('48');
  await dialog.getByLabel('Video height').fill('32');
  await expect(dialog.getByTestId('video-frames')).toHaveText('12 frames, 2.00 s');
  await page.evaluate(() => {
    const w = window as unknown as { keysSeen: number };
    w.keysSeen = 0;
    addEventListener('keydown', () => w.keysSeen++, true);
  });
  const downloaded = page.waitForEvent('download', { timeout: 420_000 });
  const t0 = Date.now();
  await dialog.getByRole('button', { name: 'Export video' }).click();
  const bar = dialog.getByRole('progressbar', { name: 'Export progress' });
  await expect.poll(async () => Number(await bar.getAttribute('value')), { timeout: 120_000 }).toBeGreaterThan(0);
  const tFirst = Date.now();
  // While frames render, each key press reaches the page within a second.
  for (let k = 1; k <= 3; k++) {
    const t = Date.now();
    await page.keyboard.press('Shift');
    await expect.poll(() => page.evaluate(() => (window as unknown as { keysSeen: number }).keysSeen)).toBe(k);
    expect(Date.now() - t, `key press ${k} answered`).toBeLessThan(1000);
  }
  const download = await downloaded;
  test.info().annotations.push({
    type: 'export time (ms)',
    description: `to the first frame's progress ${tFirst - t0}, to the download ${Date.now() - t0}`,
  });
  expect(download.suggestedFilename()).toBe('sliding-sphere.webm');
  const bytes = await readFile((await download.path())!);
  const facts = await videoFacts(bytes);
  expect(facts.mimeType).toMatch(/^video\/webm; codecs="vp(09|8)/);
  expect([facts.width, facts.height, facts.frames]).toEqual([48, 32, 12]);
  expect(facts.duration).toBeCloseTo(2, 3);
  facts.timestamps.forEach((t, i) => expect(t).toBeCloseTo(i / 6, 3));
  // Decoded: the sphere left and low at 0 s, centred at 1 s, right and high at the last frame.
  const [early, middle, late] = (await decodeFrames(context, baseURL!, bytes, [0, 1, 11 / 6])).map((f) =>
    objectCentre(f),
  );
  expect(early.x).toBeLessThan(0.38);
  expect(middle.x).toBeGreaterThan(0.45);
  expect(middle.x).toBeLessThan(0.55);
  expect(late.x).toBeGreaterThan(0.6);
  expect(early.y).toBeGreaterThan(middle.y + 0.05);
  expect(middle.y).toBeGreaterThan(late.y + 0.03);
  await expect(dialog).toBeHidden();
});

test('Cancel stops a video export at once and nothing downloads', async ({ page }) => {
  test.setTimeout(240_000);
  const dialog = await openDialog(page);
  await dialog.getByLabel('End time (s)').fill('20');
  await dialog.getByLabel('Frames per second').fill('30');
  await dialog.getByLabel('Video width').fill('64');
  await dialog.getByLabel('Video height').fill('48');
  await expect(dialog.getByTestId('video-frames')).toHaveText('600 frames, 20.00 s');
  const downloads: string[] = [];
  page.on('download', (d) => downloads.push(d.suggestedFilename()));
  await dialog.getByRole('button', { name: 'Export video' }).click();
  const bar = dialog.getByRole('progressbar', { name: 'Export progress' });
  await expect.poll(async () => Number(await bar.getAttribute('value')), { timeout: 120_000 }).toBeGreaterThan(1);
  await expect(dialog.getByRole('status')).toHaveText(/^Frame \d+ of 600$/);
  const t = Date.now();
  await dialog.getByRole('button', { name: 'Cancel' }).click();
  await expect(dialog).toBeHidden({ timeout: 5000 });
  expect(Date.now() - t).toBeLessThan(5000);
  await page.waitForTimeout(3000);
  expect(downloads).toEqual([]);
  // The next export starts afresh and runs to the end.
  await page.getByRole('button', { name: 'Export video' }).click();
  await dialog.getByLabel('Video format').selectOption('zip');
  await dialog.getByLabel('End time (s)').fill('0.5');
  await dialog.getByLabel('Frames per second').fill('4');
  await dialog.getByLabel('Video width').fill('32');
  await dialog.getByLabel('Video height').fill('24');
  const [zip] = await Promise.all([
    page.waitForEvent('download', { timeout: 120_000 }),
    dialog.getByRole('button', { name: 'Export video' }).click(),
  ]);
  expect(zip.suggestedFilename()).toBe('sliding-sphere-frames.zip');
  const { unzipSync } = await import('fflate');
  const files = unzipSync(await readFile((await zip.path())!));
  expect(Object.keys(files).sort()).toEqual(['frame-0000.png', 'frame-0001.png']);
  expect([...files['frame-0001.png'].subarray(1, 4)].map((c) => String.fromCharCode(c)).join('')).toBe('PNG');
});

test('Export PNG shows the view at the timeline playhead: keyframes and Time nodes at that time, at the chosen size', async ({
  page,
}) => {
  test.setTimeout(240_000);
  const dialog = await openDialog(page);
  await dialog.getByRole('button', { name: 'Cancel' }).click();
  // The playhead to 1 s, halfway: keyframed x = 0, and the Time node lifts the sphere to y = 0.5.
  await page.evaluate(() => {
    type E = {
      playback: { getState(): { seek(t: number, a: unknown): void } };
      docs: { getState(): { doc: { animation?: unknown } } };
    };
    const editor = (window as unknown as { __sdfgraph: { editor: E } }).__sdfgraph.editor;
    editor.playback.getState().seek(1, editor.docs.getState().doc.animation);
  });
  await page.getByRole('button', { name: 'Export PNG' }).click();
  const png = page.getByRole('dialog', { name: 'Export PNG' });
  await png.getByRole('spinbutton', { name: 'Image width' }).fill('96');
  await png.getByRole('spinbutton', { name: 'Image height' }).fill('64');
  await png.getByRole('spinbutton', { name: 'Samples per pixel' }).fill('2');
  const [download] = await Promise.all([
    page.waitForEvent('download', { timeout: 120_000 }),
    png.getByRole('button', { name: 'Export image' }).click(),
  ]);
  const image = PNG.sync.read(await readFile((await download.path())!));
  expect([image.width, image.height]).toEqual([96, 64]);
  const at = objectCentre({ width: image.width, height: image.height, data: new Uint8Array(image.data) });
  // At 0 s it would stand at x 0.3 of the width, y 0.44 of the height (the first video frame).
  expect(at.x).toBeGreaterThan(0.45);
  expect(at.x).toBeLessThan(0.55);
  expect(at.y).toBeLessThan(0.38);
});

test('without WebCodecs the dialog offers PNG frames in a zip and says why', async ({ page }) => {
  // A browser without a video encoder (an older one, or an insecure page).
  await page.addInitScript(() => {
    delete (window as unknown as { VideoEncoder?: unknown }).VideoEncoder;
  });
  const dialog = await openDialog(page);
  await expect(dialog.getByLabel('Video format')).toHaveValue('zip');
  await expect(
    dialog.getByText('This browser has no WebCodecs video encoder: the frames are exported as PNGs in a zip.'),
  ).toBeVisible();
  await expect(dialog.getByRole('option', { name: 'WebM (VP9 or VP8) (not in this browser)' })).toBeDisabled();
  await expect(dialog.getByRole('option', { name: 'MP4 (H.264) (not in this browser)' })).toBeDisabled();
});
