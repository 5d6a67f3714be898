import type { GraphNode, SceneDocument } from '@sdfgraph/graph';
import { compileGraph } from '@sdfgraph/compiler';
import { evalCountAt } from '../../packages/cli/src/headless';
import { expect, rgb, test } from '../support/renderHarness';
import { primaryRay, STAGE, stageDoc, stageHits, dot, sub, type Camera } from './stage';

/**
 * Pixel values that are known exactly. Depth mode writes clamp(t / depthRange) with no gamma
 * (shaders/raymarch/main.glsl, sg_mode 1) and misses as 1; the value goes through the half-float
 * accumulation target to the 8-bit canvas, so the expected byte is round(255 * t / depthRange)
 * within one step.
 */

const groundOnly: SceneDocument = {
  format: 'sdfgraph',
  version: 1,
  name: 'Ground plane',
  nodes: [
    {
      id: 'ground',
      kind: 'sdf.plane',
      params: { normal: [0, 1, 0], offset: 0 },
      position: { x: 0, y: 0 },
    } as GraphNode,
    { id: 'out', kind: 'scene.output', params: {}, position: { x: 220, y: 0 } } as GraphNode,
  ],
  edges: [{ from: { node: 'ground', port: 'out' }, to: { node: 'out', port: 'shape' } }],
  output: 'out',
};

const depthByte = (t: number, range: number) => Math.round(255 * Math.min(1, t / range));

test('depth mode: a plane 5 units below a camera looking straight down has the exact expected grey', async ({
  harness,
}) => {
  const [w, h] = [200, 160];
  const camera: Camera = { eye: [0, 5, 0], target: [0, 0, 0], up: [0, 0, -1], fov: 45 };
  const img = await harness.render({
    doc: groundOnly,
    camera,
    options: { mode: 'depth', depthRange: 20 },
    size: [w, h],
    time: 0,
  });
  expect([img.width, img.height]).toEqual([w, h]);
  // At the centre the ray is (almost exactly) the plane normal: t = 5, 255 * 5 / 20 = 63.75.
  const centre = rgb(img, w / 2, h / 2);
  expect(Math.abs(centre[0] - 64), `centre pixel ${centre}`).toBeLessThanOrEqual(1);
  expect(centre[1]).toBe(centre[0]);
  expect(centre[2]).toBe(centre[0]);
  // Every pixel: t = 5 / cos(angle to the normal), grey.
  const bad: string[] = [];
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      const { rd } = primaryRay(camera, w, h, x, y);
      const want = depthByte(5 / -rd[1], 20);
      const got = rgb(img, x, y);
      if (got.some((c) => Math.abs(c - want) > 1)) bad.push(`(${x},${y}) ${got} want ${want}`);
    }
  }
  expect(bad.slice(0, 10), `${bad.length} pixels off`).toEqual([]);
  // The corners are further away than the centre: the mapping is distance along the ray, not z.
  expect(rgb(img, 0, 0)[0]).toBeGreaterThan(centre[0] + 5);
});

test('depth mode of the stage matches the analytic distance of every pixel away from silhouettes', async ({
  harness,
}) => {
  const [w, h] = STAGE.size;
  const img = await harness.render({
    doc: stageDoc(),
    options: { mode: 'depth', depthRange: 40 },
    size: [w, h],
    time: 0,
  });
  const hits = stageHits(w, h);
  const pixelRadius = Math.tan((STAGE.camera.fov * Math.PI) / 360) / h;
  const bad: string[] = [];
  const counts = { sky: 0, ground: 0, box: 0, sphere: 0 };
  for (let y = 1; y < h - 1; y++) {
    for (let x = 1; x < w - 1; x++) {
      const hit = hits[y * w + x];
      // Only pixels whose neighbours see the same thing (silhouettes are sub-pixel uncertain) and
      // ground nearer than 40 (beyond it grazing rays may stop early; the far limit is 100).
      if ([-1, 0, 1].some((dy) => [-1, 0, 1].some((dx) => hits[(y + dy) * w + x + dx].kind !== hit.kind))) continue;
      if (hit.kind === 'ground' && hit.t > 35) continue;
      counts[hit.kind]++;
      const got = rgb(img, x, y);
      if (hit.kind === 'sky') {
        if (got.some((c) => c !== 255)) bad.push(`sky (${x},${y}) ${got} want 255`);
        continue;
      }
      // The march stops once |f| < max(epsilon, pixel cone radius * t) (Keinert et al.'s cone
      // epsilon), i.e. up to that distance / cos(incidence) short of the surface.
      const { rd } = primaryRay(STAGE.camera, w, h, x, y);
      const threshold = Math.max(1e-3, pixelRadius * hit.t);
      const lo = depthByte(hit.t - threshold / Math.max(1e-3, -dot(rd, hit.n)), 40);
      const hi = depthByte(hit.t, 40);
      if (got.some((c) => c < lo - 1 || c > hi + 1)) bad.push(`${hit.kind} (${x},${y}) ${got} want ${lo}..${hi}`);
    }
  }
  expect(bad.slice(0, 10), `${bad.length} pixels off`).toEqual([]);
  // The stage really shows all four.
  expect(counts.sky).toBeGreaterThan(2500);
  expect(counts.ground).toBeGreaterThan(5000);
  expect(counts.box).toBeGreaterThan(1000);
  expect(counts.sphere).toBeGreaterThan(1000);
});

test('a ray that misses the scene bounds takes exactly zero march steps', async ({ harness }) => {
  const [w, h] = STAGE.size;
  const doc = stageDoc({ ground: false });
  const compiled = compileGraph(doc, { target: 'webgl2' });
  if (!compiled.ok) throw new Error(JSON.stringify(compiled.diagnostics));
  expect(compiled.bounded).toBe(true);
  const bound = compiled.packUniforms(doc, 0).sceneBound!;
  expect(bound).not.toBeNull();
  // Which pixels' rays pass the bounding sphere by more than 2% of its radius, and which pass through it.
  const missesBound: [number, number][] = [];
  const insideBound: [number, number][] = [];
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      const { ro, rd } = primaryRay(STAGE.camera, w, h, x, y);
      const oc = sub(ro, [bound[0], bound[1], bound[2]]);
      const along = -dot(oc, rd);
      const miss = Math.sqrt(Math.max(0, dot(oc, oc) - along * along)) - bound[3];
      if (miss > 0.02 * bound[3]) missesBound.push([x, y]);
      else if (miss < -0.02 * bound[3]) insideBound.push([x, y]);
    }
  }
  expect(missesBound.length).toBeGreaterThan(1000);
  expect(insideBound.length).toBeGreaterThan(1000);

  // (marching.spec.ts compares the same two renders, renderOnce shares them.)
  const on = await harness.renderOnce({
    doc,
    options: { mode: 'steps', bounds: 'on', countEvals: true },
    size: [w, h],
    time: 0,
  });
  const off = await harness.renderOnce({
    doc,
    options: { mode: 'steps', bounds: 'off', countEvals: true },
    size: [w, h],
    time: 0,
  });
  const onMissing = missesBound.map(([x, y]) => evalCountAt(on, x, y));
  expect(new Set(onMissing)).toEqual(new Set([0]));
  // Without the bound the same rays march (and miss) the long way.
  expect(Math.min(...missesBound.map(([x, y]) => evalCountAt(off, x, y)))).toBeGreaterThan(0);
  // Rays into the bound do march.
  expect(Math.min(...insideBound.map(([x, y]) => evalCountAt(on, x, y)))).toBeGreaterThan(0);

  // Steps mode without the counter: zero steps is the bottom of the heat map, sg_heat(0) = (0.05, 0.05, 0.3).
  const steps = await harness.render({
    doc,
    options: { mode: 'steps', bounds: 'on', stepsRange: 64 },
    size: [w, h],
    time: 0,
  });
  const zero = [0.05, 0.05, 0.3].map((c) => Math.round(255 * c));
  const colours = new Set(missesBound.map(([x, y]) => rgb(steps, x, y).join(',')));
  expect(colours.size, [...colours].slice(0, 5).join(' ')).toBe(1);
  const [only] = [...colours].map((c) => c.split(',').map(Number));
  only.forEach((c, i) => expect(Math.abs(c - zero[i]), `heat(0) = ${only}`).toBeLessThanOrEqual(1));
});
