import { dragWire, expect, openEditor, test } from '../fixtures';

test('an empty scene says what to do first, in the canvas and the viewport, until a shape reaches Scene Output', async ({
  page,
}) => {
  await openEditor(page);
  const canvasHint = page.getByTestId('empty-scene-hint');
  const viewHint = page.getByTestId('viewport-empty-hint');
  await expect(canvasHint).toHaveCount(0);

  await page.getByRole('button', { name: 'New', exact: true }).click();
  for (const hint of [canvasHint, viewHint]) {
    await expect(hint).toBeVisible();
    await expect(hint).toContainText('Empty scene');
    await expect(hint).toContainText(
      'Add a shape from the palette on the left (Sphere or Box, under Primitives), then connect it to Scene Output.',
    );
  }
  // The hint replaces the compile error over the previous scene's picture.
  await expect(page.getByRole('status').filter({ hasText: 'Showing the last good image' })).toHaveCount(0);

  await page
    .getByRole('navigation', { name: 'Node palette' })
    .getByRole('button', { name: 'Sphere', exact: true })
    .click();
  await expect(canvasHint).toContainText('Nothing connected to Scene Output');
  await dragWire(page, 'sphere1', 'output', 'shape');
  await expect(canvasHint).toHaveCount(0);
  await expect(viewHint).toHaveCount(0);
});
