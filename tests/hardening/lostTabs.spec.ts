import { isDeepStrictEqual } from 'node:util';
import type { Page } from '@playwright/test';
import { CATALOG } from '@sdfgraph/compiler';
import { parseDocument } from '@sdfgraph/graph';
import { AUTOSAVE_INTERVAL_MS } from '../../apps/editor/src/store/autosave';
import { compileCount, currentDoc, expect, openEditor, test } from '../fixtures';
import { crashPage, docTimeline, recordDocs } from './support';

/**
 * Lost tabs: the page's process is killed (CDP Page.crash: no pagehide, no unload, so no last-moment
 * save) in the middle of a slider drag and in the middle of a structural edit. The reopened editor
 * must hold a valid graph that was current at most one autosave interval before the kill. The
 * write itself needs a moment, so WRITE_SLACK_MS is allowed on top (its measured value is logged).
 */

const WRITE_SLACK_MS = 400;

/** Checks the reopened document against what the killed page went through; returns how old it was. */
async function expectRecent(next: Page, killedAt: number, entries: [number, string][]): Promise<number> {
  const restored = await currentDoc(next);
  expect(parseDocument(JSON.stringify(restored), CATALOG).ok, 'the reopened graph is valid').toBe(true);
  const index = entries.findLastIndex(([, text]) => isDeepStrictEqual(JSON.parse(text), restored));
  expect(index, 'the reopened graph is one the page had').toBeGreaterThanOrEqual(0);
  // It was current until the next change (or until the kill).
  const currentUntil = index + 1 < entries.length ? entries[index + 1][0] : killedAt;
  const age = killedAt - currentUntil;
  expect(age, `the reopened graph was replaced ${age} ms before the kill`).toBeLessThanOrEqual(
    AUTOSAVE_INTERVAL_MS + WRITE_SLACK_MS,
  );
  return age;
}

// The drag grows the radius past the camera: a march that starts inside a solid once took its whole
// step cap a pixel (2.8 s frames in SwiftShader, and a stalled drag); tests/visual/marching.spec.ts
// now holds that case to a few dozen evaluations.
test('a tab killed in the middle of a slider drag reopens with the graph of at most one autosave interval before', async ({
  page,
  context,
}) => {
  // A small scene, so that each step of the drag is handled (and drawn) faster than the autosave
  // interval: a debounced save would then never run during the drag.
  await openEditor(page);
  await page.getByRole('button', { name: 'New', exact: true }).click();
  await page.getByRole('button', { name: 'Sphere', exact: true }).click();
  // Wire it to the output (opened as a file: the drag under test is the slider's, not a wire's).
  const small = (await currentDoc(page)) as { output: string; edges: unknown[] };
  small.edges = [{ from: { node: 'sphere1', port: 'out' }, to: { node: small.output, port: 'shape' } }];
  await page.locator('.sg-toolbar input[type=file]').setInputFiles({
    name: 'small.sdfgraph.json',
    mimeType: 'application/json',
    buffer: Buffer.from(JSON.stringify(small)),
  });
  await expect.poll(async () => ((await currentDoc(page)) as { edges: unknown[] }).edges.length).toBe(1);
  // Let the opened scene's shader compile first: a compile holds the page for seconds in a software
  // renderer, and the drag must be the only thing going on.
  let last = -1;
  await expect
    .poll(
      async () => {
        const now = await compileCount(page);
        const settled = now === last;
        last = now;
        return settled;
      },
      { intervals: [1000] },
    )
    .toBe(true);
  await page.getByTestId('node-sphere1').click();
  const slider = page.getByRole('slider', { name: 'radius', exact: true });
  const box = (await slider.boundingBox())!;
  const y = box.y + box.height / 2;
  await recordDocs(page);
  const compilesBefore = await compileCount(page);
  await page.mouse.move(box.x + 4, y);
  await page.mouse.down();
  // Eight seconds of dragging, never letting go: a debounced save would never have fired.
  const start = Date.now();
  // Every position lies on the slider's track (beyond its end the value would stop changing, and a kill
  // in such a stretch would find no change in the last interval): 100 steps across its width, repeated.
  for (let i = 1; Date.now() - start < 8_000 && i < 800; i++) {
    await page.mouse.move(box.x + 4 + ((i % 100) / 100) * (box.width - 8), y);
    await page.waitForTimeout(30);
  }
  const { now, entries } = await docTimeline(page);
  expect((await compileCount(page)) - compilesBefore, 'shader compiles during the drag').toBe(0);
  // The drag's last stretch of changes, each less than an autosave interval after the one before (a
  // busy page can stall the drag earlier on; a debounce would have saved during such a stall):
  // throughout it, and until the kill, a debounced save would never have fired.
  let first = entries.length - 1;
  while (first > 1 && entries[first][0] - entries[first - 1][0] < AUTOSAVE_INTERVAL_MS) first--;
  const stretch = entries.slice(first);
  const gaps = stretch.slice(1).map(([t], i) => t - stretch[i][0]);
  expect(stretch.length, 'the drag changed the document many times in a row').toBeGreaterThan(6);
  expect(now - stretch[0][0], 'the uninterrupted stretch lasted several autosave intervals').toBeGreaterThan(
    3 * AUTOSAVE_INTERVAL_MS,
  );
  expect(
    now - stretch[stretch.length - 1][0],
    'the last change came less than an interval before the kill',
  ).toBeLessThan(AUTOSAVE_INTERVAL_MS);
  await crashPage(page);

  const next = await context.newPage();
  await openEditor(next);
  const age = await expectRecent(next, now, entries);
  console.log(
    `slider drag: ${entries.length} states, the last ${stretch.length} at most ${Math.max(...gaps)} ms apart ` +
      `over ${now - stretch[0][0]} ms; the reopened one was replaced ${age} ms before the kill`,
  );
});

test('a tab killed in the middle of a structural edit reopens with a valid graph of at most one autosave interval before', async ({
  page,
  context,
}) => {
  await openEditor(page);
  await page.getByRole('button', { name: 'New', exact: true }).click();
  await recordDocs(page);
  for (const title of ['Sphere', 'Box', 'Smooth Union'])
    await page.getByRole('button', { name: title, exact: true }).click();
  await page.getByRole('button', { name: 'Frame all' }).click();
  await expect(page.getByTestId('node-smoothUnion1')).toBeVisible();
  await page.waitForTimeout(400);
  // A wire dragged from the sphere towards the union, held: the connection is half made.
  const from = (await page
    .locator('.react-flow__handle.source[data-nodeid="sphere1"][data-handleid="out"]')
    .boundingBox())!;
  const to = (await page
    .locator('.react-flow__handle.target[data-nodeid="smoothUnion1"][data-handleid="a"]')
    .boundingBox())!;
  await page.mouse.move(from.x + from.width / 2, from.y + from.height / 2);
  await page.mouse.down();
  await page.mouse.move((from.x + to.x) / 2, (from.y + to.y) / 2, { steps: 8 });
  await expect(page.locator('.react-flow__connectionline')).toBeAttached();
  const { now, entries } = await docTimeline(page);
  await crashPage(page);

  const next = await context.newPage();
  await openEditor(next);
  const age = await expectRecent(next, now, entries);
  const ids = ((await currentDoc(next)) as { nodes: { id: string }[] }).nodes.map((n) => n.id);
  console.log(`structural edit: reopened with ${ids.join(', ')}; replaced ${age} ms before the kill`);
});
