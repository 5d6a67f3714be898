import { currentDoc, expect, openEditor, test } from '../fixtures';

type Doc = {
  name?: string;
  nodes: { id: string; kind: string; position: { x: number; y: number } }[];
  edges: unknown[];
};
const doc = async (page: import('@playwright/test').Page) => (await currentDoc(page)) as Doc;

test('palette drag-and-drop, copy/paste, duplicate, delete and undo', async ({ page }) => {
  await openEditor(page);
  await page.getByRole('button', { name: 'New', exact: true }).click();
  const canvas = page.getByTestId('graph-canvas');
  const box = (await canvas.boundingBox())!;
  await page
    .getByRole('button', { name: 'Torus', exact: true })
    .dragTo(canvas, { targetPosition: { x: 140, y: box.height - 140 } });
  await expect(page.getByTestId('node-torus1')).toBeVisible();

  await page.getByTestId('node-torus1').click();
  await page.keyboard.press('ControlOrMeta+c');
  await page.keyboard.press('ControlOrMeta+v');
  await expect(page.getByTestId('node-torus2')).toBeVisible();
  await page.keyboard.press('ControlOrMeta+d');
  await expect(page.getByTestId('node-torus3')).toBeVisible();
  expect((await doc(page)).nodes.map((n) => n.id)).toEqual(['output', 'torus1', 'torus2', 'torus3']);

  // Box-select everything, delete (the Scene Output stays), then undo the delete in one step.
  await page.keyboard.press('ControlOrMeta+a');
  await page.keyboard.press('Delete');
  expect((await doc(page)).nodes.map((n) => n.id)).toEqual(['output']);
  await page.keyboard.press('ControlOrMeta+z');
  expect((await doc(page)).nodes.map((n) => n.id)).toEqual(['output', 'torus1', 'torus2', 'torus3']);
  await page.keyboard.press('ControlOrMeta+Shift+z');
  expect((await doc(page)).nodes.map((n) => n.id)).toEqual(['output']);
});

test('clicking a surface in the viewport selects the node that made it', async ({ page }) => {
  await openEditor(page);
  const canvas = page.getByTestId('viewport-canvas');
  const b = (await canvas.boundingBox())!;
  // Find a pixel over some primitive with the same picking the viewport uses, then click it.
  const hit = await page.evaluate(
    ({ w, h }) => {
      const r = (
        window as unknown as {
          __sdfgraph: { renderer: { pick(x: number, y: number): { nodeId: string | null } | null } };
        }
      ).__sdfgraph.renderer;
      for (let y = h * 0.3; y < h * 0.8; y += 8)
        for (let x = w * 0.2; x < w * 0.8; x += 8) {
          const p = r.pick(x, y);
          if (p?.nodeId && !p.nodeId.startsWith('plane') && !p.nodeId.startsWith('ground'))
            return { x, y, node: p.nodeId };
        }
      return null;
    },
    { w: b.width, h: b.height },
  );
  expect(hit).not.toBeNull();
  await canvas.click({ position: { x: hit!.x, y: hit!.y } });
  await expect
    .poll(() =>
      page.evaluate(
        () =>
          (
            window as unknown as { __sdfgraph: { store: { getState(): { selection: string[] } } } }
          ).__sdfgraph.store.getState().selection,
      ),
    )
    .toEqual([hit!.node]);
  await expect(page.getByTestId(`node-${hit!.node}`)).toHaveClass(/is-selected/);
});

test('opening a preset is undoable', async ({ page }) => {
  await openEditor(page);
  await page.getByRole('button', { name: 'New', exact: true }).click();
  await page.getByRole('button', { name: 'Sphere', exact: true }).click();
  const mine = await doc(page);
  await page.getByRole('button', { name: 'Presets', exact: true }).click();
  const gallery = page.getByRole('dialog', { name: 'Presets' });
  await expect(gallery.locator('img').first()).toBeVisible({ timeout: 60_000 });
  await gallery.getByRole('button').filter({ hasText: /./ }).nth(1).click();
  await expect(gallery).toBeHidden();
  expect((await doc(page)).nodes.length).toBeGreaterThan(2);
  await page.getByRole('button', { name: 'Undo', exact: true }).click();
  expect(await doc(page)).toEqual(mine);
});

test('a param typed out of range is refused with the reason and nothing changes', async ({ page }) => {
  await openEditor(page);
  await page.getByRole('button', { name: 'New', exact: true }).click();
  await page.getByRole('button', { name: 'Sphere', exact: true }).click();
  const entry = page.getByRole('textbox', { name: 'radius value' });
  await entry.fill('-4');
  await entry.press('Enter');
  await expect(page.getByRole('alert').filter({ hasText: 'between' })).toBeVisible();
  // The refused text stays in the focused entry, to be corrected (not reset under the user's hands).
  await expect(entry).toHaveValue('-4');
  await entry.fill('2.5');
  await entry.press('Enter');
  // The slider is logarithmic: its value is a position, and it announces the radius as its value text.
  await expect(page.getByRole('slider', { name: 'radius', exact: true })).toHaveAttribute('aria-valuetext', '2.50');
  const pastStates = await page.evaluate(
    () =>
      (
        window as unknown as { __sdfgraph: { store: { temporal: { getState(): { pastStates: unknown[] } } } } }
      ).__sdfgraph.store.temporal.getState().pastStates.length,
  );
  expect(pastStates).toBe(3);
});
