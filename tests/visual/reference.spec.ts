import { PRESETS } from '@sdfgraph/presets';
import { rawFirstFrame, rawImage, shadertoyWebgl2 } from '../../packages/cli/src/bench/rawShader';
import { REFERENCE_PRESETS, referenceSource } from '../../packages/cli/src/bench/reference';
import { meanAbsError } from '../../packages/cli/src/bench/stats';
import { expect, luma, test } from '../support/renderHarness';

/**
 * The hand-written shaders of bench/reference/ draw their preset's default picture: the benchmark
 * compares frame times of shaders that draw the same thing. 200 x 160; the preset through the render
 * harness with its default options, the reference on a raw WebGL2 canvas of the same page.
 */

const SIZE: [number, number] = [200, 160];
/** Mean absolute difference per RGB byte (0..255) the reference may have from the preset's picture. */
const LIMIT = 2;

for (const id of REFERENCE_PRESETS) {
  test(`${id}: the hand-written reference draws the preset's picture (mean difference under ${LIMIT} / 255)`, async ({
    harness,
  }) => {
    const doc = PRESETS.find((p) => p.id === id)!.document;
    const editor = await harness.render({ doc, size: SIZE, time: 0 });
    // @playwright/test's Page and playwright-core's are the same class; the cast bridges two copies of its type.
    await rawFirstFrame(harness.page as never, shadertoyWebgl2(referenceSource(id)), SIZE);
    const reference = await rawImage(harness.page as never);
    expect([reference.width, reference.height]).toEqual(SIZE);
    const error = meanAbsError(editor, reference);
    expect(error).toBeLessThan(LIMIT);
    // Not two blank pictures: lit surfaces, shadows and fog span a range of brightness.
    let [darkest, brightest] = [255, 0];
    for (let y = 0; y < SIZE[1]; y += 4) {
      for (let x = 0; x < SIZE[0]; x += 4) {
        darkest = Math.min(darkest, luma(reference, x, y));
        brightest = Math.max(brightest, luma(reference, x, y));
      }
    }
    expect(brightest - darkest).toBeGreaterThan(80);
  });
}
