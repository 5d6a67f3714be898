import { readFileSync } from 'node:fs';
import { GUARD_SCALE, STILL_PASS_MS } from '../../packages/renderer/src/adaptive';
import { expect, openEditor, test } from '../fixtures';
import { shot } from './support';

/**
 * Worst-case settings: the deepest fractal (Mandelbox at its 20-iteration cap, every surface a
 * mirror), every effect on at its maximum, 4096 march and shadow steps, 3 reflection bounces, 9
 * samples a pixel, 4 drawing-buffer pixels per CSS pixel and 4096 progressive frames. On SwiftShader
 * one full-resolution frame of this takes minutes, and before adaptive resolution covered still
 * views and timed probe frames first, the page froze (a click waited over a minute). Now the render
 * scale drops to what fits and the page answers clicks within seconds while it keeps rendering.
 */

type R = {
  stats: { frames: number; scale: number; frameTimeMs: number | null; compilingMs: number | null };
  getOptions(): Record<string, unknown>;
};
type W = { __sdfgraph: { renderer: R; store: { getState(): { doc: { name?: string } } } } };

function worstScene(): string {
  const doc = JSON.parse(readFileSync('packages/presets/scenes/mandelbox.sdfgraph.json', 'utf8'));
  doc.name = 'Worst case';
  for (const n of doc.nodes) {
    if (n.kind === 'fractal.mandelbox') n.params.iterations = 20;
    if (n.kind === 'mat.material') n.params.reflectivity = 1;
  }
  doc.render = {
    maxSteps: 4096,
    maxStepsCap: 4096,
    shadows: true,
    shadowSteps: 4096,
    shadowMaxDistance: 10000,
    aoStrength: 20,
    sssStrength: 5,
    glowStrength: 5,
    fogDensity: 0.05,
    reflectionBounces: 3,
    aaSamples: 9,
    aperture: 0.2,
  };
  return JSON.stringify(doc);
}

test('worst-case settings keep the page responsive: the render scale drops instead of the page freezing', async ({
  page,
}) => {
  test.setTimeout(480_000);
  // This browser's viewer preferences at their heaviest (adaptive resolution is on by default).
  await page.addInitScript(() =>
    localStorage.setItem('sdfgraph:layout', JSON.stringify({ viewer: { pixelRatio: 4, maxFrames: 4096 } })),
  );
  await openEditor(page);
  await page
    .locator('.sg-toolbar input[type=file]')
    .setInputFiles({ name: 'worst.sdfgraph.json', mimeType: 'application/json', buffer: Buffer.from(worstScene()) });
  // Compiling the 4096-step, 9-sample, 3-bounce shader is the one long wait (seconds on SwiftShader).
  await expect
    .poll(() => page.evaluate(() => (window as unknown as W).__sdfgraph.store.getState().doc.name), {
      timeout: 120_000,
    })
    .toBe('Worst case');
  const options = await page.evaluate(() => (window as unknown as W).__sdfgraph.renderer.getOptions());
  expect(options).toMatchObject({
    maxSteps: 4096,
    maxStepsCap: 4096,
    shadows: true,
    reflectionBounces: 3,
    aaSamples: 9,
    pixelRatio: 4,
    adaptiveResolution: true,
  });

  const stats = () => page.evaluate(() => ({ ...(window as unknown as W).__sdfgraph.renderer.stats }));
  // The shader compiles in the background (the old scene stays); SwiftShader finishes it on its
  // first draw, which keeps the GPU process, but not the page, busy for a long while.
  await expect.poll(async () => (await stats()).compilingMs, { timeout: 240_000 }).toBeNull();
  await expect.poll(async () => (await stats()).scale, { timeout: 60_000 }).toBeLessThan(0.35);
  const before = await stats();

  // Clicks are handled (and painted) within seconds while frames keep coming.
  const tabs = ['Render', 'Inspector', 'Problems', 'Code'];
  const times: number[] = [];
  for (const name of tabs) {
    const tab = page.getByRole('tab', { name: new RegExp(`^${name}`) });
    const t0 = Date.now();
    await tab.click({ timeout: 10_000 });
    await expect(tab).toHaveAttribute('aria-selected', 'true', { timeout: 10_000 });
    times.push(Date.now() - t0);
  }
  const after = await stats();
  const summary = `scale ${after.scale}, frame ${after.frameTimeMs?.toFixed(0)} ms, clicks ${times.join(', ')} ms, frames ${before.frames} -> ${after.frames}`;
  test.info().annotations.push({ type: 'worst case', description: summary });
  console.log(`worst case: ${summary}`);
  // Before the fix a click here waited over a minute; seconds are the floor on a busy SwiftShader.
  for (const t of times) expect(t).toBeLessThan(10_000);
  // Rendering goes on through the clicks (a pass, drawn in tiles, may take up to STILL_PASS_MS).
  await expect
    .poll(async () => (await stats()).frames, {
      message: 'rendering went on during the clicks',
      timeout: 2 * STILL_PASS_MS + 20_000,
    })
    .toBeGreaterThan(before.frames);
  expect(after.scale).toBeLessThan(0.35);
  // Passes (drawn in short tiles) fit the still-view limit, or the scale is at its floor (1/64: on
  // SwiftShader this scene costs a millisecond or more a pixel). Either way a frame is 256 to 4096
  // times cheaper than the full-resolution one that took minutes.
  expect(after.scale === GUARD_SCALE || after.frameTimeMs! <= STILL_PASS_MS).toBe(true);
  await shot(page, 'worst-case');
});
