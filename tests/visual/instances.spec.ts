import { expandInstances } from '@sdfgraph/graph';
import { CATALOG } from '@sdfgraph/compiler';
import { chainScene } from '../../packages/compiler/testing/instances';
import { diffStats, expect, luma, region, test } from '../support/renderHarness';

/**
 * Instances draw what their expanded twins draw (issue 16): the chain scene (8 link instances, one
 * instance with a shape input, one holding instances of another definition) through one function per
 * definition, and the same scene with every instance replaced by a copy of its nodes.
 */
test('an instanced scene renders the pixels of its expanded twin', async ({ harness }) => {
  const doc = chainScene(8);
  const twin = expandInstances(doc, CATALOG);
  const [w, h] = [160, 100];
  const a = await harness.render({ doc, size: [w, h], time: 0 });
  const b = await harness.render({ doc: twin, size: [w, h], time: 0 });
  const all = region(w, h, () => true);
  const stats = diffStats(a, b, all);
  // The same maths in another order of calls: at most a rounding step here and there.
  expect(stats.mean, JSON.stringify(stats)).toBeLessThan(0.05);
  expect(stats.max, JSON.stringify(stats)).toBeLessThanOrEqual(3);
  // Not two blank pictures: the links stand out of the ground and sky.
  let min = 255;
  let max = 0;
  for (const [x, y] of all) {
    const l = luma(a, x, y);
    min = Math.min(min, l);
    max = Math.max(max, l);
  }
  expect(max - min).toBeGreaterThan(60);
});
