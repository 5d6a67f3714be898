import { currentDoc, expect, openEditor, test, viewportHash } from '../fixtures';
import { shot, waitSaved } from './support';

/**
 * GPU faults: the WebGL context lost in the middle of editing, and a shader the driver rejects.
 * Both keep every edit and show what happened; neither loses the image for good.
 */

type Doc = { nodes: { id: string; params: Record<string, unknown> }[]; edges: { from: { node: string } }[] };
type LoseExt = { loseContext(): void; restoreContext(): void };
type R = { gl: WebGL2RenderingContext; on(name: string, fn: () => void): () => void; stats: { compiles: number } };
type W = { __sdfgraph: { renderer: R } };

test('context lost mid-edit: the view says it is paused, edits made meanwhile are kept, and the restored image is the edited scene', async ({
  page,
}) => {
  await openEditor(page);
  const original = await viewportHash(page);

  await page.evaluate(async () => {
    const r = (window as unknown as W).__sdfgraph.renderer;
    const ext = r.gl.getExtension('WEBGL_lose_context') as LoseExt;
    const lost = new Promise<void>((res) => r.on('contextlost', () => res()));
    ext.loseContext();
    await lost;
    (window as unknown as { __lose: LoseExt }).__lose = ext;
  });
  const paused = page.getByTestId('view-paused');
  await expect(paused).toContainText('3D view paused');
  await expect(paused).toContainText('nothing is lost');

  // Edits while the context is gone: a param (uniform upload) and a structural change (recompile). The first view
  // frames the output and the nodes near it, so the whole graph is brought into view before clicking nodes.
  await page.getByRole('button', { name: 'Frame all' }).click();
  await page.getByTestId('node-sphere2').click();
  const radius = page.getByRole('textbox', { name: 'radius value' });
  await radius.fill('0.4');
  await radius.press('Enter');
  await page.getByTestId('node-translate6').click();
  await page.keyboard.press('Delete');
  await expect(page.getByTestId('node-translate6')).toHaveCount(0);
  await page.getByRole('textbox', { name: 'name' }).fill('Edited while lost');
  await expect(paused).toBeVisible();
  await shot(page, 'context-lost');
  const edited = (await currentDoc(page)) as Doc;
  expect(edited.nodes.find((n) => n.id === 'sphere2')!.params.radius).toBe(0.4);
  expect(edited.nodes.some((n) => n.id === 'translate6')).toBe(false);

  await page.evaluate(async () => {
    const r = (window as unknown as W).__sdfgraph.renderer;
    const restored = new Promise<void>((res) => r.on('contextrestored', () => res()));
    (window as unknown as { __lose: LoseExt }).__lose.restoreContext();
    await restored;
  });
  await expect(paused).toBeHidden();
  const afterRestore = await viewportHash(page);
  expect(afterRestore).not.toBe(original);
  expect(await currentDoc(page)).toEqual(edited);

  // A fresh page renders the autosaved edited scene: the same pixels, exactly.
  await waitSaved(page);
  await page.reload();
  await openEditor(page);
  expect(await currentDoc(page)).toEqual(edited);
  expect(await viewportHash(page)).toBe(afterRestore);
});

test('a shader the driver rejects keeps the last good image and names the node on the canvas and in the problems panel', async ({
  page,
}) => {
  await openEditor(page);
  const good = await viewportHash(page);
  const compiles = await page.evaluate(() => (window as unknown as W).__sdfgraph.renderer.stats.compiles);

  // Test hook (docs/reliability.md): the next shader fails in the driver at a line of node sphere2.
  await page.evaluate(() =>
    (
      window as unknown as { __sdfgraph: { debug: { breakShaderAt(id: string): void } } }
    ).__sdfgraph.debug.breakShaderAt('sphere2'),
  );
  // Any structural edit compiles a new shader: here a node added from the palette.
  await page.getByRole('button', { name: 'Torus', exact: true }).click();
  const onNode = page.getByTestId('node-sphere2').locator('.sg-node-problem');
  await expect(onNode).toContainText('sgTestMissing_');
  await expect(page.getByTestId('shader-failure')).toContainText('at node sphere2');
  await page.getByRole('tab', { name: /Problems/ }).click();
  const problem = page
    .getByRole('list', { name: 'Problems' })
    .getByRole('listitem')
    .filter({ hasText: 'sgTestMissing_' });
  await expect(problem.getByRole('button', { name: 'sphere2' })).toBeVisible();
  await expect(problem).toContainText('Shader:');
  expect(await page.evaluate(() => (window as unknown as W).__sdfgraph.renderer.stats.compiles)).toBe(compiles + 1);
  await shot(page, 'shader-failure');
  // The renderer kept the last good program: the same pixels as before the failed compile.
  expect(await viewportHash(page)).toBe(good);
  // Clicking the problem selects the node.
  await problem.getByRole('button', { name: 'sphere2' }).click();
  await expect(page.getByTestId('node-sphere2')).toHaveClass(/is-selected/);

  // The next compile is healthy again: the problem goes, the image is the current scene's.
  await page.getByRole('button', { name: 'Box', exact: true }).click();
  await expect(page.getByTestId('shader-failure')).toBeHidden();
  await expect(onNode).toHaveCount(0);
  expect(await viewportHash(page)).toBe(good);
});
