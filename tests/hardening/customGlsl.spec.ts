import { currentDoc, expect, openEditor, test } from '../fixtures';
import { waitSaved } from './support';

/**
 * A custom GLSL node in a file from someone else can only affect the picture (issue 16). Its worst case,
 * a body of nested loops that would run 10^6 steps for every pixel at every march step, is refused by the
 * checker before it reaches the GPU or the CPU evaluator: the page stays responsive, the message names the
 * loop's line, and the user's own scene is one Undo away.
 */

type Doc = { nodes: { id: string; kind: string }[]; definitions?: { id: string }[] };

const HEAVY = [
  'float f(vec3 p) {',
  '  float d = length(p) - 0.5;',
  '  for (int i = 0; i < 1000; i++) {',
  '    for (int j = 0; j < 1000; j++) {',
  '      d += 0.000001 * sin(float(i + j));',
  '    }',
  '  }',
  '  return d;',
  '}',
].join('\n');

const hostile = {
  format: 'sdfgraph',
  version: 2,
  name: 'Million steps',
  definitions: [{ id: 'heavy', name: 'Heavy', params: [], shapes: [], glsl: { code: HEAVY } }],
  nodes: [
    { id: 'heavy1', kind: 'def.heavy', params: {}, position: { x: 0, y: 0 } },
    { id: 'output', kind: 'scene.output', params: {}, position: { x: 260, y: 0 } },
  ],
  edges: [{ from: { node: 'heavy1', port: 'out' }, to: { node: 'output', port: 'shape' } }],
  output: 'output',
};

test('a file whose custom body loops 10^6 times neither freezes the page nor loses the scene it replaced', async ({
  page,
}) => {
  await openEditor(page);
  await page.getByRole('button', { name: 'New', exact: true }).click();
  await page.getByRole('button', { name: 'Capsule', exact: true }).click();
  await waitSaved(page);
  const mine = ((await currentDoc(page)) as Doc).nodes.map((n) => n.id).sort();
  expect(mine).toContain('capsule1');

  await page.locator('.sg-toolbar input[type=file]').setInputFiles({
    name: 'million.sdfgraph.json',
    mimeType: 'application/json',
    buffer: Buffer.from(JSON.stringify(hostile)),
  });
  await expect.poll(async () => ((await currentDoc(page)) as Doc).definitions?.map((d) => d.id)).toEqual(['heavy']);

  // Refused at its costliest loop, before any shader or CPU evaluation could run it.
  const message = page.locator('.sg-viewport-message');
  await expect(message).toContainText('Definition "Heavy", line 3: f can run 2,002,003 statements per point');
  // The page answers at once: a round trip through the page and a click that edits the document.
  const start = Date.now();
  for (let i = 0; i < 5; i++) await page.evaluate(() => new Promise((r) => requestAnimationFrame(r)));
  expect(Date.now() - start).toBeLessThan(5000);
  await page.evaluate(() =>
    (window as never as { __sdfgraph: { store: { getState(): { select(ids: string[]): void } } } }).__sdfgraph.store
      .getState()
      .select(['heavy1']),
  );
  await expect(page.getByTestId('glsl-errors')).toContainText('line 3 f can run 2,002,003 statements per point');
  // The file itself is kept as it came (nothing of it is dropped), and Undo brings the user's scene back.
  expect(((await currentDoc(page)) as Doc).nodes.map((n) => n.id).sort()).toEqual(['heavy1', 'output']);
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect.poll(async () => ((await currentDoc(page)) as Doc).nodes.map((n) => n.id).sort()).toEqual(mine);
});
