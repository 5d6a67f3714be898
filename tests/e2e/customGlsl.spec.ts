import type { Page } from '@playwright/test';
import { currentDoc, expect, openEditor, test, viewportHash } from '../fixtures';

type Doc = {
  nodes: { id: string; kind: string }[];
  definitions?: { id: string; glsl?: { code: string } }[];
};

const at = (x: number, y: number) => ({ x, y });

/** A scene with one custom GLSL node, "blob" (a sphere of its param radius), on the origin. */
function blobScene(code: string) {
  return {
    format: 'sdfgraph',
    version: 2,
    name: 'Custom blob',
    camera: { eye: [0, 0.4, 4], target: [0, 0, 0], fov: 45 },
    definitions: [
      {
        id: 'blob',
        name: 'Blob',
        params: [{ name: 'radius', type: 'float', default: 0.6, min: 0.1, max: 2 }],
        shapes: [],
        glsl: { code, lipschitz: 1 },
      },
    ],
    nodes: [
      { id: 'blob1', kind: 'def.blob', params: { radius: 0.6 }, position: at(0, 0) },
      { id: 'output', kind: 'scene.output', params: {}, position: at(260, 0) },
    ],
    edges: [{ from: { node: 'blob1', port: 'out' }, to: { node: 'output', port: 'shape' } }],
    output: 'output',
  };
}

const SPHERE = 'float f(vec3 p) {\n  return length(p) - radius;\n}';

async function openScene(page: Page, scene: object) {
  await page.locator('.sg-toolbar input[type=file]').setInputFiles({
    name: 'scene.sdfgraph.json',
    mimeType: 'application/json',
    buffer: Buffer.from(JSON.stringify(scene)),
  });
}

/** Replaces the code in the inspector's editor by typing it (CodeMirror turns each newline into an indent). */
async function typeCode(page: Page, lines: string[]) {
  const content = page.getByTestId('glsl-code').locator('.cm-content');
  await content.click();
  await page.keyboard.press('ControlOrMeta+a');
  await page.keyboard.press('Delete');
  // Typed flush left, line by line: the editor keeps the previous line's indent, so no leading spaces.
  for (const [i, line] of lines.entries()) {
    if (i > 0) {
      await page.keyboard.press('Enter');
      await page.keyboard.press('Shift+Home');
      await page.keyboard.press('Delete');
    }
    await page.keyboard.insertText(line);
  }
}

const storedCode = async (page: Page) => ((await currentDoc(page)) as Doc).definitions?.[0]?.glsl?.code;

/** Pixels of the middle band that differ from the top-left corner (background): how much shape is shown. */
async function shapePixels(page: Page): Promise<number> {
  await viewportHash(page);
  return page.evaluate(() => {
    type R = { readPixels(): { width: number; height: number; data: Uint8Array } };
    const { width, height, data } = (
      window as unknown as { __sdfgraph: { renderer: R } }
    ).__sdfgraph.renderer.readPixels();
    let n = 0;
    for (let y = Math.floor(height * 0.25); y < Math.floor(height * 0.75); y++)
      for (let x = 0; x < width; x++) {
        const i = 4 * (y * width + x);
        if (Math.abs(data[i] - data[0]) + Math.abs(data[i + 1] - data[1]) + Math.abs(data[i + 2] - data[2]) > 24) n++;
      }
    return n;
  });
}

test('a custom GLSL node: edited code redraws; a bad body shows its line and keeps the last picture', async ({
  page,
}) => {
  await openEditor(page);
  await openScene(page, blobScene(SPHERE));
  await expect.poll(async () => ((await currentDoc(page)) as Doc).nodes.length).toBe(2);
  await page.evaluate(() =>
    (window as never as { __sdfgraph: { store: { getState(): { select(ids: string[]): void } } } }).__sdfgraph.store
      .getState()
      .select(['blob1']),
  );
  await expect(page.getByTestId('glsl-code')).toBeVisible();
  await expect(page.getByTestId('glsl-status')).toHaveText('The code is valid GLSL for a node.');
  const sphere = await shapePixels(page);
  expect(sphere).toBeGreaterThan(500);

  // A box of half size radius/2 (Quilez's sdBox): a smaller, square silhouette.
  await typeCode(page, [
    'float f(vec3 p) {',
    'vec3 d = abs(p) - vec3(radius * 0.5);',
    'return length(max(d, 0.0)) + min(max(d.x, max(d.y, d.z)), 0.0);',
    '}',
  ]);
  await expect.poll(() => storedCode(page)).toContain('abs(p) - vec3(radius * 0.5)');
  // The compile follows the stored code after a moment: wait for the picture to change.
  await expect.poll(() => shapePixels(page), { timeout: 30_000 }).toBeLessThan(sphere * 0.8);
  expect(await shapePixels(page)).toBeGreaterThan(100);
  const goodHash = await viewportHash(page);

  // A body that uses a name it never declared: the message at line 3, in the list and on the line.
  await typeCode(page, ['float f(vec3 p) {', 'vec3 d = abs(p) - vec3(radius);', 'return length(q) - 0.1;', '}']);
  await expect(page.getByTestId('glsl-errors')).toHaveText('line 3 Unknown name "q"');
  await expect(page.getByTestId('glsl-code').locator('.cm-lintRange-error')).toHaveText('q');
  await expect.poll(() => storedCode(page)).toContain('length(q)');
  // The document keeps the bad text (nothing typed is lost); the compile refuses it at its line.
  await expect(page.locator('.sg-viewport')).toContainText('Showing the last good image');
  await expect(page.locator('.sg-viewport')).toContainText('line 3: Unknown name "q"');
  expect(await viewportHash(page)).toBe(goodHash);
  await page.screenshot({ path: 'tmp/glsl-shots/bad.png' });
});

test('New GLSL node adds a definition and a selected instance with valid code', async ({ page }) => {
  await openEditor(page);
  await page.getByRole('button', { name: 'New', exact: true }).click();
  await page.getByRole('button', { name: 'New GLSL node' }).click();
  const doc = (await currentDoc(page)) as Doc;
  expect(doc.definitions?.map((d) => d.id)).toEqual(['glslNode']);
  expect(doc.nodes.map((n) => n.kind)).toContain('def.glslNode');
  await expect(page.getByTestId('glsl-status')).toHaveText('The code is valid GLSL for a node.');
  // The bounding sphere is off until asked for; on, it is a unit sphere at the origin.
  await page.getByRole('checkbox', { name: 'bounding sphere' }).check();
  await expect
    .poll(
      async () =>
        ((await currentDoc(page)) as { definitions: { glsl: { bound?: unknown } }[] }).definitions[0].glsl.bound,
    )
    .toEqual({ center: [0, 0, 0], radius: 1 });
  await page.getByRole('region', { name: 'GLSL bounds' }).scrollIntoViewIfNeeded();
  await page.screenshot({ path: 'tmp/glsl-shots/new-node.png' });
});
