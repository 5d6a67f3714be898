import { currentDoc, expect, openEditor, test } from '../fixtures';

type Doc = { nodes: { id: string; kind: string; params: Record<string, unknown> }[] };
const param = async (page: import('@playwright/test').Page, id: string, name: string) =>
  ((await currentDoc(page)) as Doc).nodes.find((n) => n.id === id)!.params[name];

async function newScene(page: import('@playwright/test').Page): Promise<void> {
  await openEditor(page);
  await page.getByRole('button', { name: 'New', exact: true }).click();
  await expect.poll(async () => ((await currentDoc(page)) as Doc).nodes.length).toBe(1);
}

test('the radius slider is logarithmic: radius 1 sits near the middle, and the slider reaches 10 and 0.01', async ({
  page,
}) => {
  await newScene(page);
  await page
    .getByRole('navigation', { name: 'Node palette' })
    .getByRole('button', { name: 'Sphere', exact: true })
    .click();
  const slider = page.getByRole('slider', { name: 'radius', exact: true });
  await expect(slider).toHaveAttribute('aria-valuetext', '0.65');
  const entry = page.getByRole('textbox', { name: 'radius value' });
  await entry.fill('1');
  await entry.press('Enter');
  // 0.001..100 is five decades; 1 is three of them in: 60% of the way (it was at 1% when linear).
  await expect(slider).toHaveValue('600');
  await expect(slider).toHaveAttribute('aria-valuetext', '1');
  await slider.fill('800');
  expect(await param(page, 'sphere1', 'radius')).toBe(10);
  await slider.fill('200');
  expect(await param(page, 'sphere1', 'radius')).toBe(0.01);
  await expect(entry).toHaveValue('0.01');
});

test('the colour has an editable hex field: bad text is refused with a message, Enter applies, Undo restores', async ({
  page,
}) => {
  await newScene(page);
  await page
    .getByRole('navigation', { name: 'Node palette' })
    .getByRole('button', { name: 'Material', exact: true })
    .click();
  const hex = page.getByRole('textbox', { name: 'color hex' });
  const before = await param(page, 'material1', 'color');
  const shown = await hex.inputValue();
  expect(shown).toMatch(/^#[0-9a-f]{6}$/);

  await hex.fill('#12zz45');
  await hex.press('Enter');
  await expect(page.getByRole('alert').filter({ hasText: '"#12zz45" is not a colour' })).toContainText(
    'six hex digits, as #e7957c',
  );
  await expect(hex).toHaveAttribute('aria-invalid', 'true');
  expect(await param(page, 'material1', 'color')).toEqual(before);

  await hex.fill('3366CC');
  await hex.press('Enter');
  await expect(hex).toHaveValue('#3366cc');
  expect(await param(page, 'material1', 'color')).toEqual([0.0331, 0.1329, 0.6038]);
  await expect(page.locator('input[type=color][aria-label="color"]')).toHaveValue('#3366cc');

  // Leaving the field applies too.
  await hex.fill('#f80');
  await hex.blur();
  expect(await param(page, 'material1', 'color')).toEqual([1, 0.2462, 0]);

  await page.getByRole('button', { name: 'Undo', exact: true }).click();
  expect(await param(page, 'material1', 'color')).toEqual([0.0331, 0.1329, 0.6038]);
  await expect(hex).toHaveValue('#3366cc');
  await page.getByRole('button', { name: 'Undo', exact: true }).click();
  expect(await param(page, 'material1', 'color')).toEqual(before);
  await expect(hex).toHaveValue(shown);
});

test('the stats overlay names each figure, and the steps and quality modes show what their colours mean', async ({
  page,
}) => {
  await openEditor(page);
  const stats = page.getByRole('group', { name: 'Render statistics' });
  await expect(stats.getByRole('img', { name: /^Frame rate: (idle|\d+ fps)$/ })).toHaveAttribute(
    'title',
    /Frames drawn per second/,
  );
  await expect(stats.getByRole('img', { name: /^Frame time: / })).toHaveAttribute(
    'title',
    /Time to draw the last frame/,
  );
  await expect(stats.getByRole('img', { name: /^Render scale: \d+%$/ })).toHaveAttribute(
    'title',
    /Resolution the view draws at/,
  );
  await expect(stats.getByRole('img', { name: /^Frames accumulated: \d+$/ })).toBeVisible();
  await expect(stats.getByRole('img', { name: /^Shader compiles: \d+$/ })).toHaveAttribute(
    'title',
    /param changes never do/,
  );

  await expect(page.getByTestId('mode-legend')).toHaveCount(0);
  const mode = page.getByRole('combobox', { name: 'View mode' });
  await mode.selectOption('steps');
  const steps = page.getByRole('group', { name: 'Steps mode legend' });
  await expect(steps).toContainText('March steps per pixel');
  await expect(steps).toContainText('red: 128');
  await page.locator('.sg-viewport').screenshot({ path: test.info().outputPath('steps-legend.png') });
  await mode.selectOption('quality');
  await page.locator('.sg-viewport').screenshot({ path: test.info().outputPath('quality-legend.png') });
  await expect(page.getByRole('group', { name: 'Quality mode legend' })).toContainText('Green: an exact distance');
  await mode.selectOption('color');
  await expect(page.getByTestId('mode-legend')).toHaveCount(0);
});
