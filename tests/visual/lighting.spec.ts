import type { Light, SceneDocument, Vec3 } from '@sdfgraph/graph';
import { expect, rgb, test, toByte, type Rendered, type RenderHarness } from '../support/renderHarness';
import { interior, primaryRay, STAGE, stageDoc, stageHits } from './stage';

/**
 * Lights, the sky and the lighting models on the effects stage (stage.ts): exact values where the
 * template's formula is known (the sky), and what a light must and must not change elsewhere.
 */

const [W, H] = STAGE.size;
const hits = stageHits(W, H);
const ray = (x: number, y: number) => primaryRay(STAGE.camera, W, H, x, y);
const HORIZON: Vec3 = [0.5, 0.6, 0.75];
const ZENITH: Vec3 = [0.12, 0.28, 0.62];
const QUIET = { fogDensity: 0, aoStrength: 0, reflectionBounces: 0 } as const;
const sun: Light = {
  type: 'directional',
  direction: [0.5, 0.8, 0.33],
  color: [1, 1, 1],
  intensity: 1,
  shadows: true,
  softness: 16,
};

function render(harness: RenderHarness, doc: SceneDocument, options: Record<string, unknown>): Promise<Rendered> {
  return harness.renderOnce({ doc, options, size: STAGE.size, time: 0 });
}

test('the sky: a ray that misses sees the horizon-to-zenith gradient (mix by the square root of its height)', async ({
  harness,
}) => {
  const img = await render(harness, stageDoc(), { ...QUIET, sky: true, skyHorizon: HORIZON, skyZenith: ZENITH });
  const sky = interior(hits, W, H, 'sky', 1, (_h, x, y) => ray(x, y).rd[1] > 0.03);
  expect(sky.length).toBeGreaterThan(200);
  const bad = sky.filter(([x, y]) => {
    const t = Math.sqrt(ray(x, y).rd[1]);
    const want = HORIZON.map((h, i) => toByte(h + (ZENITH[i] - h) * t));
    return rgb(img, x, y).some((c, i) => Math.abs(c - want[i]) > 1);
  });
  expect(bad.slice(0, 5)).toEqual([]);
});

test('lights: the single render light written as lights draws the same, a red point light reddens what faces it only in red', async ({
  harness,
}) => {
  for (const lighting of ['classic', 'pbr'] as const) {
    const options = { ...QUIET, lighting, lightDirection: sun.direction, lightColor: sun.color };
    const implicit = await render(harness, stageDoc(), options);
    const explicit = await render(harness, { ...stageDoc(), lights: [sun] }, options);
    expect(Buffer.from(explicit.data).equals(Buffer.from(implicit.data)), lighting).toBe(true);

    const lamp: Light = {
      type: 'point',
      position: [-1.5, 0.9, 3.2],
      color: [1, 0, 0],
      intensity: 3,
      shadows: false,
      softness: 16,
    };
    const red = await render(harness, { ...stageDoc(), lights: [sun, lamp] }, options);
    // The box's front face (normal +z, towards the lamp): red rises, green and blue stay.
    const front = interior(hits, W, H, 'box', 2, (h) => 'n' in h && h.n[2] > 0.9);
    expect(front.length).toBeGreaterThan(50);
    let redder = 0;
    for (const [x, y] of front) {
      const [r0, g0, b0] = rgb(implicit, x, y);
      const [r1, g1, b1] = rgb(red, x, y);
      if (r1 > r0 + 10) redder++;
      expect(
        Math.abs(g1 - g0) + Math.abs(b1 - b0),
        `${lighting} (${x},${y}) ${[r0, g0, b0]} -> ${[r1, g1, b1]}`,
      ).toBeLessThanOrEqual(2);
    }
    expect(redder / front.length, lighting).toBeGreaterThan(0.9);
  }
});

/** The stage with the sphere's material replaced (format version 2 Material params). */
function withSphere(material: Record<string, unknown>): SceneDocument {
  const doc = stageDoc();
  const nodes = doc.nodes.map((n) => (n.id === 'sphereMat' ? { ...n, params: { ...n.params, ...material } } : n));
  return { ...doc, nodes };
}

test('pbr: a gold metal takes its colour from the environment it reflects (F0 = colour), not dark grey', async ({
  harness,
}) => {
  const gold = { color: [1, 0.78, 0.35], metalness: 1, roughness: 0.15, reflectivity: 0 };
  const options = { ...QUIET, lighting: 'pbr', sky: true };
  const img = await render(harness, { ...withSphere(gold), lights: [sun] }, options);
  const sphere = interior(hits, W, H, 'sphere', 2, (h) => 'n' in h && h.n[1] < -0.1);
  expect(sphere.length).toBeGreaterThan(100);
  // Its lower half reflects the ground side of the environment: gold there, r > g > b in every pixel,
  // and bright (the old diffuse-only ambient, which metalness 1 switched off, left it about 95 grey).
  const mean = [0, 0, 0];
  const notGold = sphere.filter(([x, y]) => {
    const [r, g, b] = rgb(img, x, y);
    [r, g, b].forEach((c, i) => (mean[i] += c / sphere.length));
    return !(r > g + 10 && g > b + 20);
  });
  expect(notGold.slice(0, 5).map(([x, y]) => rgb(img, x, y))).toEqual([]);
  expect(mean[0]).toBeGreaterThan(140);
});

test('pbr: a tone curve keeps a light brighter than white from clipping flat, with its hue and shading', async ({
  harness,
}) => {
  const front = interior(hits, W, H, 'box', 2, (h) => 'n' in h && h.n[2] > 0.9);
  expect(front.length).toBeGreaterThan(50);
  const lit = async (intensity: number) => {
    const img = await render(
      harness,
      { ...stageDoc(), lights: [{ ...sun, intensity }] },
      { ...QUIET, lighting: 'pbr' },
    );
    const values = front.map(([x, y]) => rgb(img, x, y));
    return {
      red255: values.filter(([r]) => r >= 255).length,
      hue: values.filter(([r, g, b]) => r > g && g > b).length,
      red: values.reduce((sum, [r]) => sum + r, 0) / values.length,
    };
  };
  // The orange box (0.9, 0.5, 0.2) under 6x light has linear red near 1.8 (the old code: 255 on the
  // whole face); tone mapped no channel reaches 255, hue (r > g > b) is kept, and more light still
  // reads brighter.
  const strong = await lit(6);
  const stronger = await lit(12);
  expect({ red255: strong.red255, hue: strong.hue }).toEqual({ red255: 0, hue: front.length });
  expect(stronger.red).toBeGreaterThan(strong.red + 1);
});
