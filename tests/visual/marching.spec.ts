import { compileGraph, type CullStyle } from '@sdfgraph/compiler';
import { CULL_STYLES } from '../../packages/cli/src/bench/gpuExport';
import { bakedScene, countingScene } from '../../packages/cli/src/bench/instrument';
import { scalingScene } from '../../packages/cli/src/bench/scenes';
import { evalCountAt } from '../../packages/cli/src/headless';
import { diffStats, expect, rgb, test, type Image } from '../support/renderHarness';
import { interior, STAGE, stageDoc, stageHits, type Hit } from './stage';

/**
 * The march itself on the stage without its ground (a bounded scene): the bounding sphere (paper
 * 3.3.3) and supersampling.
 */

const [W, H] = STAGE.size;
const doc = stageDoc({ ground: false });
const hits = stageHits(W, H, false);
const at = (x: number, y: number) => hits[y * W + x];
const all = Array.from({ length: W * H }, (_, i) => [i % W, Math.floor(i / W)] as [number, number]);

test('the bounds option changes no pixel of a bounded scene but lowers its step count', async ({ harness }) => {
  const on = await harness.render({ doc, options: { bounds: 'on' }, size: STAGE.size, time: 0 });
  const off = await harness.render({ doc, options: { bounds: 'off' }, size: STAGE.size, time: 0 });
  const auto = await harness.render({ doc, options: { bounds: 'auto' }, size: STAGE.size, time: 0 });
  // Not one pixel changes: without the option the march lands a sample on the bounding sphere's
  // entry and from there takes the same samples as with it (march.glsl).
  expect(diffStats(on, off, all).max, 'largest channel difference, bounds on vs off').toBe(0);
  // Also with every effect that marches its own rays (reflection, shadows, AO, glow) and supersampling.
  const effects = { shadows: true, aoStrength: 3, glowStrength: 0.8, reflectionBounces: 2, aaSamples: 4 } as const;
  const onFx = await harness.render({ doc, options: { ...effects, bounds: 'on' }, size: STAGE.size, time: 0 });
  const offFx = await harness.render({ doc, options: { ...effects, bounds: 'off' }, size: STAGE.size, time: 0 });
  expect(diffStats(onFx, offFx, all).max, 'largest channel difference with effects').toBe(0);
  expect(diffStats(onFx, on, all).max, 'the effects changed the picture').toBeGreaterThan(20);
  // With a ground plane the sphere bounds the objects and the plane is met by ray intersection
  // (march.glsl): the option still changes no pixel.
  const grounded = stageDoc();
  const onGround = await harness.render({
    doc: grounded,
    options: { ...effects, bounds: 'on' },
    size: STAGE.size,
    time: 0,
  });
  const offGround = await harness.render({
    doc: grounded,
    options: { ...effects, bounds: 'off' },
    size: STAGE.size,
    time: 0,
  });
  expect(diffStats(onGround, offGround, all).max, 'largest channel difference with a ground plane').toBe(0);
  // auto means on for a bounded scene.
  expect(diffStats(auto, on, all).max).toBe(0);

  // The step count, exactly, from the evaluation counter (steps mode counts only the primary march).
  const count = async (bounds: 'on' | 'off') => {
    const img = await harness.renderOnce({
      doc,
      options: { mode: 'steps', countEvals: true, bounds },
      size: STAGE.size,
      time: 0,
    });
    return all.map(([x, y]) => evalCountAt(img, x, y));
  };
  const stepsOn = await count('on');
  const stepsOff = await count('off');
  const sum = (v: number[]) => v.reduce((a, b) => a + b, 0);
  expect(sum(stepsOn)).toBeLessThan(0.6 * sum(stepsOff));
  // No pixel gets noticeably slower; most get faster.
  const slower = all.filter((_, i) => stepsOn[i] > stepsOff[i] + 2);
  expect(slower.length, `pixels slower with bounds: ${slower.slice(0, 5)}`).toBeLessThan(all.length * 0.01);
  expect(all.filter((_, i) => stepsOn[i] < stepsOff[i]).length).toBeGreaterThan(all.length * 0.5);
  // Rays that miss everything gain the most: with the bound they skip the march entirely.
  const sky = interior(hits, W, H, 'sky', 1).map(([x, y]) => y * W + x);
  const solid = [...interior(hits, W, H, 'box', 1), ...interior(hits, W, H, 'sphere', 1)].map(([x, y]) => y * W + x);
  const mean = (v: number[], idx: number[]) => idx.reduce((s, i) => s + v[i], 0) / idx.length;
  expect(mean(stepsOff, sky) - mean(stepsOn, sky)).toBeGreaterThan(mean(stepsOff, solid) - mean(stepsOn, solid));
});

/** Pixels on the sphere's silhouette against the sky: a pixel of each kind among its 4 neighbours. */
function silhouette(): [number, number][] {
  const out: [number, number][] = [];
  const kind = (x: number, y: number): Hit['kind'] => at(x, y).kind;
  for (let y = 2; y < H - 2; y++) {
    for (let x = 2; x < W - 2; x++) {
      const ks = [kind(x, y), kind(x + 1, y), kind(x - 1, y), kind(x, y + 1), kind(x, y - 1)];
      if (ks.includes('sphere') && ks.includes('sky') && !ks.includes('box')) out.push([x, y]);
    }
  }
  return out;
}

test('supersampling smooths silhouettes and leaves flat interiors alone', async ({ harness }) => {
  // A matte sphere: more contrast against the sky than its mirror image of the sky.
  const matte = stageDoc({ ground: false, sphereReflectivity: 0 });
  const depth = (aaSamples: number) =>
    harness.render({ doc: matte, options: { mode: 'depth', depthRange: 20, aaSamples }, size: STAGE.size, time: 0 });
  const colour = (aaSamples: number) =>
    harness.render({ doc: matte, options: { aaSamples }, size: STAGE.size, time: 0 });
  const d1 = await depth(1);
  const c1 = await colour(1);
  const d4 = await depth(4);
  const c4 = await colour(4);
  expect(d4.res.options.aaSamples).toBe(4);
  const edge = silhouette();
  expect(edge.length).toBeGreaterThan(100);
  // In depth mode the sphere is ~255 * 10 / 20 and the sky 255: anything well between is a blend.
  const sphereGrey = Math.round((255 * 10.6) / 20);
  const blended = (img: Image) =>
    edge.filter(([x, y]) => {
      const v = rgb(img, x, y)[0];
      return v > sphereGrey + 20 && v < 235;
    });
  const levels = (img: Image) => new Set(blended(img).map(([x, y]) => rgb(img, x, y)[0])).size;
  // One sample per pixel: a pixel is sphere or sky, nothing between.
  expect(blended(d1).length).toBeLessThan(edge.length * 0.02);
  // Four: a quarter, half or three quarters of a pixel covered gives a blend.
  expect(blended(d4).length).toBeGreaterThan(edge.length * 0.3);
  expect(levels(d1)).toBeLessThanOrEqual(1);
  expect(levels(d4)).toBeGreaterThanOrEqual(3);

  // Flat interiors: the 4 samples average a smooth field, so the colour barely moves.
  const flat = [...interior(hits, W, H, 'box', 3), ...interior(hits, W, H, 'sky', 3)];
  const f = diffStats(c4, c1, flat);
  expect(f.mean).toBeLessThan(0.1);
  expect(f.max).toBeLessThanOrEqual(1);
  const sphere = diffStats(c4, c1, interior(hits, W, H, 'sphere', 3));
  expect(sphere.mean).toBeLessThan(0.3);
  expect(sphere.max).toBeLessThanOrEqual(3);
  // While the silhouette does change.
  const e = diffStats(c4, c1, edge);
  expect(e.changed).toBeGreaterThan(edge.length * 0.3);
  expect(e.mean).toBeGreaterThan(3);
  expect(e.mean).toBeGreaterThan(10 * sphere.mean);
});

test('a camera inside a solid sees its inner walls at their true distance, in a few evaluations a pixel', async ({
  harness,
}) => {
  // A sphere of radius 10 around the camera (the lost-tab drag grows a sphere past the camera the same way).
  const R = 10;
  const eye: [number, number, number] = [0, 0, 4];
  const room: typeof doc = {
    format: 'sdfgraph',
    version: 1,
    name: 'Inside a sphere',
    nodes: [
      { id: 'ball', kind: 'sdf.sphere', params: { radius: R }, position: { x: 0, y: 0 } },
      { id: 'out', kind: 'scene.output', params: {}, position: { x: 220, y: 0 } },
    ],
    edges: [{ from: { node: 'ball', port: 'out' }, to: { node: 'out', port: 'shape' } }],
    output: 'out',
    camera: { eye, target: [0, 0, 0] as [number, number, number], up: [0, 1, 0] as [number, number, number], fov: 45 },
  };
  const size: [number, number] = [81, 61];
  const row = 30;
  // Depth of the wall along the row through the image centre: |eye + t rd| = R (main.glsl's camera).
  const wall = (x: number) => {
    const u = (2 * (x + 0.5) - size[0]) / size[1];
    const dx = Math.tan((45 * Math.PI) / 360) * u;
    const len = Math.hypot(dx, 1);
    const d = [dx / len, 0, -1 / len];
    const b = eye[2] * d[2];
    return -b + Math.sqrt(b * b - (eye[2] * eye[2] - R * R));
  };
  const depth = await harness.renderOnce({ doc: room, options: { mode: 'depth', depthRange: 20 }, size, time: 0 });
  for (const x of [0, 20, 40, 60, 80]) {
    expect(Math.abs(rgb(depth, x, row)[0] - (255 * wall(x)) / 20), `depth at column ${x}`).toBeLessThanOrEqual(1.5);
  }
  // Every evaluation of the shaded picture (march, normal, AO): stepping backwards from the start,
  // as it once did, took the whole step cap (1024) in every pixel.
  const counts = await harness.renderOnce({ doc: room, options: { countEvals: true }, size, time: 0 });
  const evals = Array.from({ length: size[0] * size[1] }, (_, i) =>
    evalCountAt(counts, i % size[0], Math.floor(i / size[0])),
  );
  expect(Math.max(...evals), 'evaluations in the costliest pixel').toBeLessThan(120);
  // And the walls are shaded, not a flat fill (the red channel across the row).
  const colour = await harness.renderOnce({ doc: room, options: {}, size, time: 0 });
  const reds = [0, 40, 80].map((x) => rgb(colour, x, row)[0]);
  expect(Math.max(...reds) - Math.min(...reds), `wall shades ${reds}`).toBeGreaterThan(10);
});

test('every culling style draws the 64-shape scaling scene as the plain union (exact ones exactly), and nearest-first lazy culling culls most', async ({
  harness,
}) => {
  test.setTimeout(300_000);
  const scaling = scalingScene(64);
  const size: [number, number] = [120, 90];
  const pixels = Array.from(
    { length: size[0] * size[1] },
    (_, i) => [i % size[0], Math.floor(i / size[0])] as [number, number],
  );
  const compiled = (culling: Partial<CullStyle>) => {
    const baked = compileGraph(scaling, { bake: true, culling });
    if (!baked.ok) throw new Error('the scaling scene does not compile');
    return baked;
  };
  // A march stops anywhere within epsilon of the surface, and lazy culling takes other steps than the
  // plain union, so at the default 0.0005 two styles shade points up to that far apart: at the
  // boxes' edges, where the normal turns within that distance, 5 levels apart. A tenth of it keeps
  // the comparison about culling.
  const HIT_BAND = 5e-5;
  const draw = (culling: Partial<CullStyle>, counting = false) => {
    const baked = compiled(culling);
    const scene = counting ? countingScene(baked, scaling, 0) : bakedScene(baked, scaling);
    return harness.render({
      scene,
      camera: scaling.camera,
      size,
      time: 0,
      options: counting ? { countEvals: true } : { epsilon: HIT_BAND },
    });
  };
  const plain = await draw(CULL_STYLES.none);
  // The scene is in view: most of the picture is shapes, not sky.
  expect(new Set(pixels.map(([x, y]) => rgb(plain, x, y).join())).size).toBeGreaterThan(200);
  // Exact culling gives the plain union's distances, so the same picture; lazy culling (the default:
  // the march takes a far group's bound for its distance) takes other steps, so hits land elsewhere
  // within the threshold (HIT_BAND): a channel level at most, in few pixels.
  for (const [name, style] of Object.entries(CULL_STYLES)) {
    if (name === 'none') continue;
    const d = diffStats(await draw(style), plain, pixels);
    const lazy = compiled(style).sceneCode.includes('> sg_lazyFloor');
    const summary = `${name} vs the plain union: largest channel difference ${d.max}, ${d.changed} of ${d.count} pixels differ`;
    expect(d.max, summary).toBeLessThanOrEqual(lazy ? 1 : 0);
    expect(d.changed, summary).toBeLessThanOrEqual(lazy ? 0.01 * d.count : 0);
  }
  // Primitive evaluations a pixel (the counting build): culling skips most of the 64 shapes.
  const primitives = async (style: Partial<CullStyle>) => {
    const img = await draw(style, true);
    return pixels.reduce((s, [x, y]) => s + evalCountAt(img, x, y), 0) / pixels.length;
  };
  const [none, nearest, exact] = [
    await primitives(CULL_STYLES.none),
    await primitives(CULL_STYLES.nearest),
    await primitives(CULL_STYLES['nearest-exact']),
  ];
  expect(nearest, `primitive evaluations a pixel: nearest ${nearest}, none ${none}`).toBeLessThan(0.15 * none);
  // Lazy culling skips groups the exact walk enters (bench/gpu/cull-counts.md: 28.0 against 46.1 at 500x400).
  expect(nearest, `primitive evaluations a pixel: nearest ${nearest}, nearest-exact ${exact}`).toBeLessThan(
    0.8 * exact,
  );
});
