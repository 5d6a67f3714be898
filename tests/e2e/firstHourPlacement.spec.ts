import { currentDoc, expect, openEditor, test } from '../fixtures';

type Doc = {
  nodes: { id: string; kind: string }[];
  edges: { from: { node: string }; to: { node: string; port: string } }[];
};

const ENTRIES = ['Sphere', 'Box', 'Smooth Union', 'Twist', 'Smooth Subtraction', 'Material'];

test('click-to-add puts every new node in sight, clear of the panels and of each other, and its handles work', async ({
  page,
}) => {
  await openEditor(page);
  await page.getByRole('button', { name: 'New', exact: true }).click();
  await expect.poll(async () => ((await currentDoc(page)) as Doc).nodes.length).toBe(1);
  await page.waitForTimeout(400);

  for (const [i, title] of ENTRIES.entries()) {
    await page
      .getByRole('navigation', { name: 'Node palette' })
      .getByRole('button', { name: title, exact: true })
      .click();
    await expect.poll(async () => ((await currentDoc(page)) as Doc).nodes.length).toBe(i + 2);
  }
  await page.waitForTimeout(300);
  const ids = ((await currentDoc(page)) as Doc).nodes.map((n) => n.id);
  const canvas = (await page.locator('.sg-canvas .react-flow__pane').boundingBox())!;
  const boxes: { id: string; x: number; y: number; width: number; height: number }[] = [];
  for (const id of ids) {
    const box = (await page.getByTestId(`node-${id}`).boundingBox())!;
    expect(box, id).not.toBeNull();
    // Fully inside the canvas pane.
    expect(box.x, `${id} left`).toBeGreaterThanOrEqual(canvas.x);
    expect(box.y, `${id} top`).toBeGreaterThanOrEqual(canvas.y);
    expect(box.x + box.width, `${id} right`).toBeLessThanOrEqual(canvas.x + canvas.width);
    expect(box.y + box.height, `${id} bottom`).toBeLessThanOrEqual(canvas.y + canvas.height);
    for (const o of boxes) {
      const apart =
        box.x >= o.x + o.width || o.x >= box.x + box.width || box.y >= o.y + o.height || o.y >= box.y + box.height;
      expect(apart, `${id} overlaps ${o.id}`).toBe(true);
    }
    boxes.push({ id, ...box });
    // Nothing covers its centre or its handles: what the user sees there is this node.
    const points = await page.evaluate((nodeId) => {
      const el = document.querySelector(`[data-testid="node-${nodeId}"]`)!;
      const r = el.getBoundingClientRect();
      const pts = [{ x: r.left + r.width / 2, y: r.top + r.height / 2, what: 'centre' }];
      for (const h of document.querySelectorAll(`.react-flow__handle[data-nodeid="${nodeId}"]`)) {
        const b = h.getBoundingClientRect();
        pts.push({
          x: b.left + b.width / 2,
          y: b.top + b.height / 2,
          what: `handle ${h.getAttribute('data-handleid')}`,
        });
      }
      return pts.map((p) => {
        const hit = document.elementFromPoint(p.x, p.y);
        return {
          what: p.what,
          ok:
            !!hit &&
            (hit === el || el.contains(hit) || hit.closest('.react-flow__node') === el.closest('.react-flow__node')),
        };
      });
    }, id);
    for (const p of points) expect(p.ok, `${id}: ${p.what} is covered`).toBe(true);
  }

  // Every new node's output handle starts a connection: wire the sphere to the output.
  const src = page.locator('.react-flow__handle.source[data-nodeid="sphere1"][data-handleid="out"]');
  const dst = page.locator('.react-flow__handle.target[data-nodeid="output"][data-handleid="shape"]');
  const a = (await src.boundingBox())!;
  const b = (await dst.boundingBox())!;
  await page.mouse.move(a.x + a.width / 2, a.y + a.height / 2);
  await page.mouse.down();
  await page.mouse.move((a.x + b.x) / 2, (a.y + b.y) / 2 + 10, { steps: 6 });
  await expect(page.locator('.react-flow__connectionline')).toHaveCount(1);
  await page.mouse.move(b.x + b.width / 2, b.y + b.height / 2, { steps: 6 });
  await page.mouse.up();
  await expect
    .poll(async () => ((await currentDoc(page)) as Doc).edges.map((e) => `${e.from.node}>${e.to.node}.${e.to.port}`))
    .toContain('sphere1>output.shape');
  await page.screenshot({ path: test.info().outputPath('placement.png') });
});
