import { expect, test, type Page } from '@playwright/test';

/**
 * The screenshots of docs/getting-started.md, made from the real editor so that they stay true:
 * `npm run docs:screenshots` writes docs/images/*.png. Each step goes through the UI the guide
 * describes (palette buttons, the Inspector's fields and Inputs lists, toolbar buttons), finding
 * nodes by the ids the store gives them and controls by their accessible names, never by position.
 */

const OUT = 'docs/images';

type Doc = {
  nodes: { id: string; kind: string }[];
  edges: { from: { node: string }; to: { node: string; port: string } }[];
};
type W = {
  __sdfgraph: {
    store: { getState(): { doc: Doc } };
    renderer: { needsFrame(): boolean; stats: { frames: number } } | null;
    editor: { live: { state: { getState(): { pending: boolean } } } };
  };
};

const doc = (page: Page) => page.evaluate(() => (window as unknown as W).__sdfgraph.store.getState().doc);

/** Waits until the viewport has compiled and drawn everything pending (its progressive frames too). */
async function settled(page: Page): Promise<void> {
  await page.waitForFunction(() => !!(window as unknown as W).__sdfgraph.renderer, undefined, { timeout: 120_000 });
  await page.evaluate(async () => {
    const h = (window as unknown as W).__sdfgraph;
    const frame = () => new Promise((r) => requestAnimationFrame(r));
    for (let i = 0; i < 3000; i++) {
      await frame();
      if (!h.editor.live.state.getState().pending && !h.renderer!.needsFrame()) break;
    }
  });
  // Toasts fade by themselves; the pictures should not show them.
  await page.waitForTimeout(300);
}

async function shot(page: Page, name: string): Promise<void> {
  await settled(page);
  await page.screenshot({ path: `${OUT}/${name}.png` });
}

/** Clicks a palette entry and returns the id of the node it added. */
async function add(page: Page, title: string): Promise<string> {
  const before = new Set((await doc(page)).nodes.map((n) => n.id));
  await page
    .getByRole('navigation', { name: 'Node palette' })
    .getByRole('button', { name: title, exact: true })
    .click();
  await expect.poll(async () => (await doc(page)).nodes.filter((n) => !before.has(n.id)).length).toBe(1);
  return (await doc(page)).nodes.find((n) => !before.has(n.id))!.id;
}

/** Selects a node on the canvas (the Inspector then edits it). */
async function select(page: Page, id: string): Promise<void> {
  await page.getByTestId(`node-${id}`).click();
  await expect(page.getByTestId(`node-${id}`)).toHaveClass(/is-selected/);
}

/** Connects `from`'s output to `to`'s input `port` through the Inspector's Inputs list, replacing what drove it. */
async function connect(page: Page, from: string, to: string, port: string): Promise<void> {
  await select(page, to);
  const old = page.getByRole('button', { name: new RegExp(`^Disconnect \\S+ from ${port}$`) });
  if (await old.count()) await old.click();
  await page.getByRole('combobox', { name: `Connect to ${port}`, exact: true }).selectOption(from);
  await expect
    .poll(async () =>
      (await doc(page)).edges.some((e) => e.from.node === from && e.to.node === to && e.to.port === port),
    )
    .toBe(true);
}

/** Types a number into the selected node's field `name` (a float param's entry box, or one axis of a vec3). */
async function setNumber(page: Page, label: string, value: number): Promise<void> {
  const box = page
    .getByRole('textbox', { name: `${label} value`, exact: true })
    .or(page.getByRole('spinbutton', { name: label, exact: true }));
  await box.first().fill(String(value));
  await box.first().press('Enter');
}

/** Sets the selected node's colour field `label` to a #rrggbb colour: typed into its hex field where there is one, else through the picker's input. */
async function setColor(page: Page, label: string, hex: string): Promise<void> {
  const typed = page.getByRole('textbox', { name: `${label} hex`, exact: true });
  const picker = page.locator(`input[type=color][aria-label="${label}"]`);
  if (await typed.count()) {
    await typed.fill(hex);
    await typed.press('Enter');
  } else {
    await picker.fill(hex);
  }
  await expect(picker).toHaveValue(hex);
}

/** Drags across the viewport from its centre (real pointer moves, as a user orbits the camera). */
async function orbit(page: Page, dx: number, dy: number): Promise<void> {
  const b = (await page.getByTestId('viewport-canvas').boundingBox())!;
  await page.mouse.move(b.x + b.width / 2, b.y + b.height / 2);
  await page.mouse.down();
  await page.mouse.move(b.x + b.width / 2 + dx, b.y + b.height / 2 + dy, { steps: 8 });
  await page.mouse.up();
}

/** Turns the mouse wheel over the viewport (negative: closer). */
async function zoom(page: Page, deltaY: number): Promise<void> {
  const b = (await page.getByTestId('viewport-canvas').boundingBox())!;
  await page.mouse.move(b.x + b.width / 2, b.y + b.height / 2);
  await page.mouse.wheel(0, deltaY);
}

async function tidy(page: Page): Promise<void> {
  await page.getByRole('button', { name: 'Auto-layout' }).click();
  await page.getByRole('button', { name: 'Frame all' }).click();
  await page.waitForTimeout(400);
}

test('getting-started screenshots', async ({ page, context }) => {
  await context.addInitScript(() => {
    if (!localStorage.getItem('sdfgraph:layout'))
      localStorage.setItem(
        'sdfgraph:layout',
        JSON.stringify({ viewer: { pixelRatio: 1, accumulate: true, maxFrames: 12, adaptiveResolution: false } }),
      );
  });
  await page.goto('/');
  await shot(page, '01-editor');

  await page.getByRole('button', { name: 'New', exact: true }).click();
  await expect(page.getByTestId('empty-scene-hint')).toBeVisible();
  await shot(page, '02-empty-scene');

  // A box minus a sphere.
  const box = await add(page, 'Box');
  const sphere = await add(page, 'Sphere');
  await select(page, sphere);
  await setNumber(page, 'radius', 0.65);
  const cut = await add(page, 'Subtraction');
  await connect(page, box, cut, 'a');
  await connect(page, sphere, cut, 'b');
  await connect(page, cut, 'output', 'shape');
  await tidy(page);
  await zoom(page, -600);
  await orbit(page, -50, 30);
  await select(page, cut);
  await shot(page, '03-box-minus-sphere');

  // A smooth union with a ring.
  const ring = await add(page, 'Torus');
  await select(page, ring);
  await setNumber(page, 'majorRadius', 0.75);
  await setNumber(page, 'minorRadius', 0.1);
  const blend = await add(page, 'Smooth Union');
  await connect(page, cut, blend, 'a');
  await connect(page, ring, blend, 'b');
  await select(page, blend);
  await setNumber(page, 'k', 0.2);
  await connect(page, blend, 'output', 'shape');
  await tidy(page);
  await select(page, blend);
  await shot(page, '04-smooth-union');

  // A domain op: twist the box before the sphere is cut out of it.
  const twist = await add(page, 'Twist');
  await connect(page, box, twist, 'shape');
  await select(page, twist);
  await setNumber(page, 'k', 1.5);
  await connect(page, twist, cut, 'a');
  await tidy(page);
  await select(page, twist);
  await shot(page, '05-twist');

  // A material, and a ground plane under it all.
  const paint = await add(page, 'Material');
  await connect(page, blend, paint, 'shape');
  await select(page, paint);
  await setColor(page, 'color', '#e07a3c');
  await setNumber(page, 'reflectivity', 0.15);
  const ground = await add(page, 'Plane');
  await select(page, ground);
  await setNumber(page, 'offset', -0.8);
  const all = await add(page, 'Union');
  await connect(page, paint, all, 'a');
  await connect(page, ground, all, 'b');
  await connect(page, all, 'output', 'shape');
  await tidy(page);
  await select(page, paint);
  await shot(page, '06-material');

  // Export: the GLSL for Shadertoy in the Code panel, then a PNG.
  await page.getByRole('combobox', { name: 'Target', exact: true }).selectOption({ label: 'Shadertoy' });
  await shot(page, '07-code');
  await page.getByRole('button', { name: 'Export PNG', exact: true }).click();
  await expect(page.getByRole('dialog', { name: 'Export PNG' })).toBeVisible();
  await shot(page, '08-export-png');
});
