import { expect, openEditor, test, viewportHash } from '../fixtures';

test('the editor with the default scene matches the golden image', async ({ page }) => {
  await openEditor(page);
  await viewportHash(page);
  await expect(page.getByTestId('save-status')).toHaveAttribute('data-status', 'saved');
  await page.mouse.move(0, 0);
  // Frame times differ run to run; everything else on screen is deterministic.
  await expect(page).toHaveScreenshot('editor-default.png', {
    mask: [page.getByTestId('stats')],
    maxDiffPixelRatio: 0.01,
    animations: 'disabled',
  });
});
