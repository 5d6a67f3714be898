import type { Page } from '@playwright/test';
import { currentDoc, expect, openEditor, test } from '../fixtures';

// Issue 19, items 4 and 7: what a first visit trips over in the editor's basics.
type Doc = { name?: string; output: string; nodes: { id: string }[]; edges: unknown[] };

const nodeIds = async (page: Page) => ((await currentDoc(page)) as Doc).nodes.map((n) => n.id);
const toast = (page: Page) => page.locator('.sg-toast > span').last();
/** Info toasts leave after 3 s; each step starts with none, so the one it expects is its own. */
const clearToasts = (page: Page) =>
  page.evaluate(() =>
    (
      window as unknown as { __sdfgraph: { editor: { ui: { setState(s: { toasts: [] }): void } } } }
    ).__sdfgraph.editor.ui.setState({ toasts: [] }),
  );
const STAYS = 'Scene Output stays: every scene has one output, and it draws whatever is connected to it.';

test.describe('deleting the Scene Output', () => {
  test('Delete, the toolbar button and Ctrl+A then Delete say why the output stays and delete the rest', async ({
    page,
  }) => {
    await openEditor(page);
    const { output } = (await currentDoc(page)) as Doc;
    const all = await nodeIds(page);
    expect(all.length).toBeGreaterThan(1);

    await page.getByTestId(`node-${output}`).click();
    await clearToasts(page);
    await page.keyboard.press('Delete');
    await expect(toast(page)).toHaveText(`${STAYS} To clear the scene, delete the nodes connected to it.`);
    expect(await nodeIds(page)).toEqual(all);

    await clearToasts(page);
    await page.getByRole('toolbar', { name: 'Graph' }).getByRole('button', { name: 'Delete', exact: true }).click();
    await expect(toast(page)).toHaveText(`${STAYS} To clear the scene, delete the nodes connected to it.`);
    expect(await nodeIds(page)).toEqual(all);

    await page.keyboard.press('Control+a');
    await clearToasts(page);
    await page.keyboard.press('Delete');
    await expect(toast(page)).toHaveText(`${STAYS} The rest of the selection was deleted.`);
    const doc = (await currentDoc(page)) as Doc;
    expect(doc.nodes.map((n) => n.id)).toEqual([output]);
    expect(doc.edges).toEqual([]);
    // The scene is now empty, and the canvas says what to do first.
    await expect(page.getByTestId('empty-scene-hint')).toBeVisible();
    await page.screenshot({ path: test.info().outputPath('after-delete-all.png') });
  });
});

test.describe('small things', () => {
  test('the tab title shows the scene name, with a dot until an edit is saved', async ({ page }) => {
    await openEditor(page);
    const { name } = (await currentDoc(page)) as Doc;
    expect(name).toBeTruthy();
    await expect(page).toHaveTitle(`${name} — sdfgraph`);
    await page.evaluate(() => {
      const w = window as unknown as { titles: string[] };
      w.titles = [];
      new MutationObserver(() => w.titles.push(document.title)).observe(document.querySelector('title')!, {
        childList: true,
        characterData: true,
        subtree: true,
      });
    });
    await page
      .getByRole('tab', { name: 'Inspector' })
      .click()
      .catch(() => undefined);
    await page.locator('#sg-scene-name').fill('Stone arch');
    await expect(page).toHaveTitle('Stone arch — sdfgraph');
    const titles = await page.evaluate(() => (window as unknown as { titles: string[] }).titles);
    expect(titles).toContain('• Stone arch — sdfgraph');
    expect(titles.at(-1)).toBe('Stone arch — sdfgraph');
  });

  test('preset cards keep their size while their thumbnails render', async ({ page }) => {
    await openEditor(page);
    await page.getByRole('button', { name: 'Presets', exact: true }).click();
    const cards = page.locator('.sg-gallery-item');
    await expect(cards.first()).toBeVisible();
    const boxes = () =>
      cards.evaluateAll((els) =>
        els.map((e) => e.getBoundingClientRect()).map((r) => [r.x, r.y, r.width, r.height].map(Math.round)),
      );
    const before = await boxes();
    expect(await page.locator('.sg-gallery-item img').count()).toBeLessThan(before.length);
    await expect(page.locator('.sg-thumb-wait')).toHaveCount(0, { timeout: 90_000 });
    await page.waitForFunction(() =>
      [...document.querySelectorAll<HTMLImageElement>('.sg-gallery-item img')].every((i) => i.complete),
    );
    expect(await boxes()).toEqual(before);
  });

  test('node titles and rows are readable at the default zoom of the default scene', async ({ page }) => {
    await openEditor(page);
    await page.waitForTimeout(300);
    const sizes = await page.evaluate(() => {
      const viewport = document.querySelector<HTMLElement>('.react-flow__viewport')!;
      const zoom = new DOMMatrix(getComputedStyle(viewport).transform).a;
      const px = (sel: string) =>
        [...document.querySelectorAll(sel)].map((e) => parseFloat(getComputedStyle(e).fontSize) * zoom);
      const pane = document.querySelector('.react-flow')!.getBoundingClientRect();
      const inView = [...document.querySelectorAll('.react-flow__node')].filter((n) => {
        const r = n.getBoundingClientRect();
        return r.left >= pane.left && r.right <= pane.right && r.top >= pane.top && r.bottom <= pane.bottom;
      });
      return {
        zoom,
        titles: px('.sg-node-title'),
        rows: px('.sg-row-name'),
        inView: inView.map((n) => n.getAttribute('data-id')),
      };
    });
    expect(Math.min(...sizes.titles), `titles at zoom ${sizes.zoom}`).toBeGreaterThanOrEqual(11);
    expect(Math.min(...sizes.rows), `rows at zoom ${sizes.zoom}`).toBeGreaterThanOrEqual(10);
    // The view opens on the Scene Output and the nodes feeding it, whole.
    const { output } = (await currentDoc(page)) as Doc;
    expect(sizes.inView).toContain(output);
    expect(sizes.inView.length).toBeGreaterThanOrEqual(2);
  });
});
