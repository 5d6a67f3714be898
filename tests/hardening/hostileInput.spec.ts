import type { Page } from '@playwright/test';
import { encodeShareHash } from '../../apps/editor/src/store/share';
import { currentDoc, expect, openEditor, test } from '../fixtures';
import { shot } from './support';

/**
 * Hostile input: names and labels from files are text, never markup. Each string below would set
 * window.__pwned (or open a dialog) if any of it ran; the page's Content-Security-Policy would also
 * refuse inline script and report it, which fails the test through the console-error fixture.
 */

type Doc = { name?: string; nodes: { id: string; label?: string; kind: string }[] };

const NAME = `<img src=x onerror="window.__pwned='name';alert(1)"><script>window.__pwned='name-script'</script>`;
const LABELS = [
  `<script>window.__pwned='label'</script>`,
  `javascript:window.__pwned='url'`,
  `<a href="javascript:alert(3)">go</a><svg onload="window.__pwned='svg'">`,
  `<iframe srcdoc="<script>parent.__pwned=1</script>"></iframe>&lt;b&gt;`,
];

/** Records dialogs and CSP reports; window.__pwned stays unset unless hostile text ran. */
async function watch(page: Page): Promise<string[]> {
  const dialogs: string[] = [];
  page.on('dialog', (d) => {
    dialogs.push(d.message());
    void d.dismiss();
  });
  await page.addInitScript(() => {
    const w = window as unknown as { __csp: string[] };
    w.__csp = [];
    document.addEventListener('securitypolicyviolation', (e) =>
      w.__csp.push(`${e.violatedDirective}: ${e.blockedURI}`),
    );
  });
  return dialogs;
}

function hostile(doc: Doc): Doc {
  const nodes = doc.nodes.map((n, i) => (i < LABELS.length ? { ...n, label: LABELS[i] } : n));
  return { ...doc, name: NAME, nodes };
}

/** Nothing ran, nothing was parsed as markup, and every string shows literally. */
async function expectInert(page: Page, doc: Doc, dialogs: string[]): Promise<void> {
  await expect(page.locator('.sg-scene-name')).toHaveText(NAME);
  for (const [i, label] of LABELS.entries()) {
    await expect(page.getByTestId(`node-${doc.nodes[i].id}`).locator('.sg-node-title')).toHaveText(label);
  }
  // The inspector shows a label in a text field, again as text.
  await page.getByTestId(`node-${doc.nodes[0].id}`).click();
  await expect(page.getByRole('textbox', { name: 'label' })).toHaveValue(LABELS[0]);
  const state = await page.evaluate(() => {
    const w = window as unknown as { __pwned?: unknown; __csp: string[] };
    const root = document.getElementById('root')!;
    return {
      pwned: w.__pwned ?? null,
      csp: w.__csp,
      injected: root.querySelectorAll(
        'img[src="x"], script, iframe, svg[onload], a[href^="javascript:"], [onerror], [onload]',
      ).length,
    };
  });
  expect(state).toEqual({ pwned: null, csp: [], injected: 0 });
  expect(dialogs).toEqual([]);
}

test('the editor page has a Content-Security-Policy without inline or eval script', async ({ page }) => {
  await openEditor(page);
  const csp = await page.locator('meta[http-equiv="Content-Security-Policy"]').getAttribute('content');
  const directives = new Map(
    (csp ?? '')
      .split(';')
      .map((d) => d.trim().split(/\s+/))
      .map(([k, ...v]) => [k, v]),
  );
  expect(directives.get('script-src')).toEqual(["'self'"]);
  expect(directives.get('default-src')).toEqual(["'self'"]);
  expect(directives.get('object-src')).toEqual(["'none'"]);
  expect(directives.get('base-uri')).toEqual(["'none'"]);
  // Every script the page runs is a file; none is inline.
  expect(await page.locator('script:not([src])').count()).toBe(0);
});

test('hostile names and labels from an opened file, a dropped file and a share link show as text and run nothing', async ({
  page,
  context,
}) => {
  const dialogs = await watch(page);
  await openEditor(page);
  const doc = hostile((await currentDoc(page)) as Doc);
  const text = JSON.stringify(doc);

  // 1. File > Open.
  await page.getByRole('button', { name: 'New', exact: true }).click();
  await page
    .locator('.sg-toolbar input[type=file]')
    .setInputFiles({ name: 'hostile.sdfgraph.json', mimeType: 'application/json', buffer: Buffer.from(text) });
  await expect.poll(async () => ((await currentDoc(page)) as Doc).name).toBe(NAME);
  await page.getByRole('button', { name: 'Frame all' }).click();
  await expectInert(page, doc, dialogs);
  await shot(page, 'hostile-names');

  // 2. Drag and drop onto the window.
  await page.getByRole('button', { name: 'New', exact: true }).click();
  await page.evaluate((content) => {
    const dt = new DataTransfer();
    dt.items.add(new File([content], 'dropped.sdfgraph.json', { type: 'application/json' }));
    const target = document.querySelector('.sg-app')!;
    target.dispatchEvent(new DragEvent('dragover', { dataTransfer: dt, bubbles: true, cancelable: true }));
    target.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
  }, text);
  await expect.poll(async () => ((await currentDoc(page)) as Doc).name).toBe(NAME);
  await page.getByRole('button', { name: 'Frame all' }).click();
  await expectInert(page, doc, dialogs);

  // 3. A share link, opened in a new tab.
  const page2 = await context.newPage();
  const dialogs2 = await watch(page2);
  await openEditor(page2, `/${encodeShareHash(doc as never)}`);
  expect(((await currentDoc(page2)) as Doc).name).toBe(NAME);
  await page2.getByRole('button', { name: 'Frame all' }).click();
  await expectInert(page2, doc, dialogs2);
  await page2.close();
});

test('a refused file with markup in its name and kinds lists the problems as text', async ({ page }) => {
  const dialogs = await watch(page);
  await openEditor(page);
  const before = await currentDoc(page);
  const bad = {
    format: 'sdfgraph',
    version: 1,
    nodes: [
      { id: 'a', kind: `<img src=x onerror="window.__pwned='kind'">`, params: {}, position: { x: 0, y: 0 } },
      { id: 'output', kind: 'scene.output', params: {}, position: { x: 0, y: 0 } },
    ],
    edges: [],
    output: 'output',
  };
  const fileName = `<img src=x onerror="window.__pwned='file'">.json`;
  await page
    .locator('.sg-toolbar input[type=file]')
    .setInputFiles({ name: fileName, mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(bad)) });
  const dialog = page.getByRole('dialog', { name: 'Could not open the scene' });
  await expect(dialog.locator('strong').first()).toHaveText(fileName);
  await expect(dialog.getByRole('list', { name: 'Import problems' })).toContainText(`<img src=x onerror=`);
  const state = await page.evaluate(() => ({
    pwned: (window as unknown as { __pwned?: unknown }).__pwned ?? null,
    csp: (window as unknown as { __csp: string[] }).__csp,
    injected: document.querySelectorAll('dialog img, dialog [onerror]').length,
  }));
  expect(state).toEqual({ pwned: null, csp: [], injected: 0 });
  expect(dialogs).toEqual([]);
  await dialog.getByRole('button', { name: 'Close', exact: true }).first().click();
  expect(await currentDoc(page)).toEqual(before);
});
