import { PRESETS } from '@sdfgraph/presets';
import { expect, pngOf, test, type Image } from '../support/renderHarness';

/**
 * Every preset in colour, depth and steps mode at the paper's 500 x 400, time 0, one frame, against
 * committed goldens (tests/visual/__screenshots__/presets.spec.ts/). The comparison is Playwright's
 * image comparator on the read-back pixels (no page screenshot, so nothing but the renderer is in
 * the image). Regenerate with `npx playwright test tests/visual/presets.spec.ts --update-snapshots`
 * after a deliberate template change, and look at every image before committing it.
 */

const MODES = ['color', 'depth', 'steps'] as const;

/** Per pixel: YIQ distance as a fraction (pixelmatch); at most 0.3 % of pixels may exceed it. */
const TOLERANCE = { threshold: 0.06, maxDiffPixelRatio: 0.003 };

/**
 * Not blank, not flat: enough distinct colours for the mode (colour shading is continuous, depth is
 * 256 greys, steps an integer heat map) and no single colour on most of the image. (In steps mode the
 * open ground and sky take no steps at all, since the plane is met by ray intersection and the objects'
 * sphere is skipped, so one colour may cover up to 90% of it.)
 */
const MIN_COLOURS = { color: 500, depth: 100, steps: 20 } as const;
function assertStructure(img: Image, mode: (typeof MODES)[number], what: string): void {
  const counts = new Map<number, number>();
  for (let i = 0; i < img.data.length; i += 4) {
    const key = (img.data[i] << 16) | (img.data[i + 1] << 8) | img.data[i + 2];
    counts.set(key, (counts.get(key) ?? 0) + 1);
  }
  const most = Math.max(...counts.values());
  expect(counts.size, `${what}: distinct colours`).toBeGreaterThan(MIN_COLOURS[mode]);
  expect(most / (img.width * img.height), `${what}: share of the commonest colour`).toBeLessThan(
    mode === 'steps' ? 0.9 : 0.6,
  );
}

for (const preset of PRESETS) {
  test.describe(preset.id, () => {
    for (const mode of MODES) {
      test(`${mode} matches the golden image`, async ({ harness }) => {
        const img = await harness.render({ doc: preset.document, options: { mode }, size: [500, 400], time: 0 });
        expect([img.width, img.height]).toEqual([500, 400]);
        expect(img.res.options.mode).toBe(mode);
        assertStructure(img, mode, `${preset.id} ${mode}`);
        expect(pngOf(img)).toMatchSnapshot(`${preset.id}-${mode}.png`, TOLERANCE);
      });
    }
  });
}
