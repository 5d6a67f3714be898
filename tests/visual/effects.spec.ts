import type { RenderOptions } from '@sdfgraph/renderer';
import type { Vec3 } from '@sdfgraph/graph';
import {
  channelDiff,
  diffStats,
  expect,
  luma,
  meanLuma,
  region,
  rgb,
  test,
  toByte,
  toLinear,
  type Image,
  type Region,
  type Rendered,
  type RenderHarness,
} from '../support/renderHarness';
import {
  add,
  closestApproach,
  interior,
  norm,
  objectsDistance,
  primaryRay,
  scale,
  softShadowBound,
  STAGE,
  stageDoc,
  stageHits,
  type Hit,
} from './stage';

/**
 * Each effect of the paper (section 3.5) on and off on the stage (stage.ts): where it must change
 * the image and where it must not, with masks from the analytic model of the stage.
 */

const [W, H] = STAGE.size;
const hits = stageHits(W, H);
const at = (x: number, y: number) => hits[y * W + x];
const ray = (x: number, y: number) => primaryRay(STAGE.camera, W, H, x, y);
type Solid = Extract<Hit, { t: number }>;
/** Half a pixel's footprint per unit distance: the template's cone epsilon (main.glsl). */
const pixelRadius = Math.tan((STAGE.camera.fov * Math.PI) / 360) / H;

/**
 * Sky well above the horizon: rays that graze the ground run out of steps and are shaded where they
 * stop (march.glsl), so the sky next to the horizon is not "missed" in the renderer's sense.
 */
const openSky = () => interior(hits, W, H, 'sky', 1, (_h, x, y) => ray(x, y).rd[1] > 0.03);

/** The stage with these options; an identical request earlier in the worker is not rendered again. */
function render(harness: RenderHarness, options: Partial<RenderOptions>): Promise<Rendered> {
  return harness.renderOnce({ doc: stageDoc(), options, size: STAGE.size, time: 0 });
}

/** Every pixel of a region as "(x,y) a vs b" when `bad` holds, for failure messages. */
function offenders(r: Region, bad: (x: number, y: number) => boolean, a: Image, b: Image): string[] {
  return r.filter(([x, y]) => bad(x, y)).map(([x, y]) => `(${x},${y}) ${rgb(a, x, y)} vs ${rgb(b, x, y)}`);
}

test('soft shadows darken the ground under the box and change nothing far from any shadow', async ({ harness }) => {
  const on = await render(harness, { shadows: true });
  const off = await render(harness, { shadows: false });
  const l = norm(STAGE.light);
  // Deep shadow: the way to the light passes at least 0.15 inside the box or the sphere.
  const deep = interior(hits, W, H, 'ground', 2, (h) => {
    const p = (h as Solid).p;
    for (let s = 0.05; s < 10;) {
      const d = objectsDistance(add(p, scale(l, s)));
      if (d < -0.15) return true;
      s += Math.max(0.01, Math.abs(d + 0.15) * 0.5);
    }
    return false;
  });
  // Lit: k * d / t stays well above 1 all the way to the light (shadowSoftness 16). The
  // shadow ray starts lifted off the surface by 4 hit epsilons (main.glsl), and the hit itself is
  // up to one epsilon (the pixel cone's radius) off the plane: take the worse of both ends.
  const lit = interior(hits, W, H, 'ground', 2, (h) => {
    const { p, t } = h as Solid;
    if (t > 30) return false;
    const eps = Math.max(1e-3, pixelRadius * t);
    const lift = Math.max(4 * eps, 0.002);
    // 3 rather than 1: the template may estimate the closest approach between samples (Aaltonen).
    return (
      Math.min(
        softShadowBound(add(p, [0, lift - eps, 0]), l, 16, 20),
        softShadowBound(add(p, [0, lift + eps, 0]), l, 16, 20),
      ) > 3
    );
  });
  expect(deep.length).toBeGreaterThan(150);
  expect(lit.length).toBeGreaterThan(2500);
  const tooBright = offenders(deep, (x, y) => luma(on, x, y) > 0.7 * luma(off, x, y), on, off);
  expect(tooBright.slice(0, 8), `${tooBright.length} of ${deep.length} shadowed pixels not darker`).toEqual([]);
  const changed = offenders(lit, (x, y) => channelDiff(on, off, x, y) > 0, on, off);
  expect(changed.slice(0, 8), `${changed.length} of ${lit.length} lit ground pixels changed`).toEqual([]);
  // Sky has no shading at all.
  expect(diffStats(on, off, openSky()).max).toBe(0);
});

test('fog keeps exp(-density t) of each surface colour: far pixels darken more than near ones, the sky not at all', async ({
  harness,
}) => {
  const density = 0.08;
  const fogged = await render(harness, { fogDensity: density });
  const clear = await render(harness, { fogDensity: 0 });
  const fog: Vec3 = [0.1, 0.12, 0.15]; // the default fogColor (shaders/raymarch/uniforms.glsl)
  const solid = (kind: 'ground' | 'box', lo: number, hi: number) =>
    interior(hits, W, H, kind, 2, (h) => (h as Solid).t >= lo && (h as Solid).t < hi);
  const near = solid('ground', 5, 8);
  const far = solid('ground', 18, 30);
  expect(near.length).toBeGreaterThan(1000);
  expect(far.length).toBeGreaterThan(500);
  const ratio = (r: Region) => meanLuma(fogged, r) / meanLuma(clear, r);
  // Luma ratios are in display space; the fog colour is darker than the ground, so they drop with distance.
  expect(ratio(near)).toBeGreaterThan(0.75);
  expect(ratio(far)).toBeLessThan(ratio(near) - 0.2);
  expect(ratio(solid('box', 0, 10))).toBeGreaterThan(ratio(far));

  // Per pixel (non-reflective surfaces, t < 15 where the march's cone epsilon moves t little):
  // linear colour = keep * clear + (1 - keep) * fog.
  const checked = [...solid('ground', 0, 15), ...solid('box', 0, 15)];
  const wrong = checked.filter(([x, y]) => {
    const keep = Math.exp(-density * (at(x, y) as Solid).t);
    const c = rgb(clear, x, y);
    return rgb(fogged, x, y).some((v, i) => Math.abs(v - toByte(keep * toLinear(c[i]) + (1 - keep) * fog[i])) > 3);
  });
  expect(
    wrong.length,
    `${wrong.length} of ${checked.length} pixels off the fog equation, e.g. ${offenders(wrong.slice(0, 3), () => true, fogged, clear)}`,
  ).toBeLessThan(checked.length * 0.01);
  // A ray that hits nothing shows the background, unfogged.
  expect(diffStats(fogged, clear, openSky()).max).toBe(0);
});

test('ambient occlusion darkens the crease between box and ground by equation (3) and leaves open ground alone', async ({
  harness,
}) => {
  // Without fog AO is a plain factor on the colour.
  const on = await render(harness, { aoStrength: 3, aoStep: 0.1, fogDensity: 0 });
  const off = await render(harness, { aoStrength: 0, fogDensity: 0 });
  // The front face of the box near the ground: AO samples p + n x see min(x, height) (the ground),
  // so ao = 1 - k * sum 2^-i max(0, i delta - height).
  const crease = interior(hits, W, H, 'box', 1, (h) => (h as Solid).n[2] === 1 && (h as Solid).p[1] < 0.12);
  expect(crease.length).toBeGreaterThan(80);
  const expectedAo = (height: number) => {
    let sum = 0;
    for (let i = 1; i <= 5; i++) sum += 2 ** -i * Math.max(0, i * 0.1 - height);
    return Math.min(1, Math.max(0, 1 - 3 * sum));
  };
  const wrong = crease.filter(([x, y]) => {
    const ao = expectedAo((at(x, y) as Solid).p[1]);
    const c = rgb(off, x, y);
    return rgb(on, x, y).some((v, i) => Math.abs(v - toByte(ao * toLinear(c[i]))) > 3);
  });
  expect(
    wrong.length,
    `crease pixels off equation (3): ${offenders(wrong.slice(0, 5), () => true, on, off)}`,
  ).toBeLessThan(crease.length * 0.02);
  expect(meanLuma(on, crease) / meanLuma(off, crease)).toBeLessThan(0.85);
  // Ground more than 1 unit from both objects: every AO sample sees the open half-space, ao = 1.
  const open = interior(hits, W, H, 'ground', 2, (h) => (h as Solid).t < 30 && objectsDistance((h as Solid).p) > 1.05);
  expect(open.length).toBeGreaterThan(2500);
  expect(diffStats(on, off, open).max).toBeLessThanOrEqual(1);
});

test('glow brightens the background next to silhouettes only', async ({ harness }) => {
  const on = await render(harness, { glowStrength: 1.5, glowRadius: 0.15 });
  const off = await render(harness, { glowStrength: 0 });
  const sky = openSky();
  const closest = new Map(
    sky.map(([x, y]) => [y * W + x, closestApproach(ray(x, y).ro, ray(x, y).rd, STAGE.maxDistance)]),
  );
  const near = sky.filter(([x, y]) => closest.get(y * W + x)! < 0.1);
  const away = sky.filter(([x, y]) => closest.get(y * W + x)! > 1.2);
  expect(near.length).toBeGreaterThan(50);
  expect(away.length).toBeGreaterThan(2500);
  // glowColor (1, 0.6, 0.2): red rises most.
  const dim = offenders(near, (x, y) => rgb(on, x, y)[0] - rgb(off, x, y)[0] < 30, on, off);
  expect(dim.slice(0, 8), `${dim.length} of ${near.length} pixels next to a silhouette not brighter`).toEqual([]);
  expect(diffStats(on, off, away).max, 'sky far from every surface').toBeLessThanOrEqual(1);
  // Glow is added to missed rays only: no surface pixel changes.
  const surfaces = [
    ...interior(hits, W, H, 'ground', 1),
    ...interior(hits, W, H, 'box', 1),
    ...interior(hits, W, H, 'sphere', 1),
  ];
  expect(diffStats(on, off, surfaces).max).toBe(0);
});

test('subsurface scattering lights up the thin box, adds its red tint, and leaves sky and open ground unchanged', async ({
  harness,
}) => {
  const on = await render(harness, { sssStrength: 2, sssStep: 0.1 });
  const off = await render(harness, { sssStrength: 0 });
  // The box is 0.4 thick: samples 0.3..0.5 into it are shallower than a half-space would be, so light gets through.
  const face = interior(hits, W, H, 'box', 2, (h) => (h as Solid).n[2] === 1 && (h as Solid).p[1] > 0.3);
  expect(face.length).toBeGreaterThan(500);
  const unlit = offenders(face, (x, y) => rgb(on, x, y)[0] - rgb(off, x, y)[0] < 15, on, off);
  expect(unlit.length, `box pixels without scattered light: ${unlit.slice(0, 5)}`).toBeLessThan(face.length * 0.05);
  const mean = (c: number) => face.reduce((s, [x, y]) => s + rgb(on, x, y)[c] - rgb(off, x, y)[c], 0) / face.length;
  // sssColor (1, 0.4, 0.3).
  expect(mean(0)).toBeGreaterThan(mean(2) + 10);
  expect(diffStats(on, off, openSky()).max).toBe(0);
  // Flat ground seen from above matches the half-space exactly: nothing scatters.
  const ground = interior(
    hits,
    W,
    H,
    'ground',
    2,
    (h, x, y) => objectsDistance((h as Solid).p) > 0.6 && -ray(x, y).rd[1] > 0.1,
  );
  expect(ground.length).toBeGreaterThan(2500);
  expect(diffStats(on, off, ground).max).toBeLessThanOrEqual(1);
});

/** Pixels within `r` of a boundary between `kind` and anything else. */
function band(kind: Hit['kind'], r: number, keep: (x: number, y: number) => boolean = () => true): Region {
  return region(W, H, (x, y) => {
    if (x < r || y < r || x >= W - r || y >= H - r || !keep(x, y)) return false;
    let inside = false;
    let outside = false;
    for (let dy = -r; dy <= r; dy++)
      for (let dx = -r; dx <= r; dx++) {
        if (at(x + dx, y + dy).kind === kind) inside = true;
        else outside = true;
      }
    return inside && outside;
  });
}

/**
 * Mean squared gradient of the 3x3-averaged luma over a region: blur lowers it, while the
 * pixel-to-pixel noise of a few accumulated lens samples mostly averages out.
 */
function edgeEnergy(img: Image, r: Region): number {
  const smooth = (x: number, y: number) => {
    let s = 0;
    for (let dy = -1; dy <= 1; dy++) for (let dx = -1; dx <= 1; dx++) s += luma(img, x + dx, y + dy);
    return s / 9;
  };
  let s = 0;
  for (const [x, y] of r) s += (smooth(x + 1, y) - smooth(x - 1, y)) ** 2 + (smooth(x, y + 1) - smooth(x, y - 1)) ** 2;
  return s / r.length;
}

test('depth of field (accumulated): the box in the focus plane stays sharp while the distant sphere blurs', async ({
  harness,
}) => {
  // Focus on the box's front face: its distance along the view axis.
  const eye = STAGE.camera.eye;
  const fw = norm([STAGE.camera.target[0] - eye[0], STAGE.camera.target[1] - eye[1], STAGE.camera.target[2] - eye[2]]);
  const face: Vec3 = [STAGE.box.center[0], STAGE.box.center[1], STAGE.box.center[2] + STAGE.box.half[2]];
  const focusDistance = (face[0] - eye[0]) * fw[0] + (face[1] - eye[1]) * fw[1] + (face[2] - eye[2]) * fw[2];
  const samples = 6;
  // A matte sphere: it stands out from the sky more than its mirror image of the sky does.
  const doc = stageDoc({ sphereReflectivity: 0 });
  const pinhole = await harness.render({ doc, options: { aperture: 0 }, size: STAGE.size, time: 0, samples });
  const lens = await harness.render({
    doc,
    options: { aperture: 0.3, focusDistance },
    size: STAGE.size,
    time: 0,
    samples,
  });
  expect(lens.res.stats.accumulatedFrames).toBe(samples);
  const boxEdge = band('box', 3, (x, y) => at(x, y).kind !== 'sphere');
  const sphereEdge = band('sphere', 4, (x, y) => at(x, y).kind !== 'box');
  const boxFace = interior(hits, W, H, 'box', 3);
  const inFocus = diffStats(lens, pinhole, [...boxEdge, ...boxFace]);
  const outOfFocus = diffStats(lens, pinhole, sphereEdge);
  expect(inFocus.mean, 'box (in focus) changed').toBeLessThan(2.5);
  expect(outOfFocus.mean, 'sphere (out of focus) unchanged').toBeGreaterThan(8);
  expect(outOfFocus.mean).toBeGreaterThan(5 * inFocus.mean);
  expect(edgeEnergy(lens, boxEdge)).toBeGreaterThan(0.75 * edgeEnergy(pinhole, boxEdge));
  expect(edgeEnergy(lens, sphereEdge)).toBeLessThan(0.5 * edgeEnergy(pinhole, sphereEdge));
});

test('reflection bounces change the reflective sphere and nothing else', async ({ harness }) => {
  const one = await render(harness, { reflectionBounces: 1 });
  const none = await render(harness, { reflectionBounces: 0 });
  expect(one.res.options.reflectionBounces).toBe(1);
  expect(none.res.options.reflectionBounces).toBe(0);
  const sphere = interior(hits, W, H, 'sphere', 2);
  const sphereDiff = diffStats(one, none, sphere);
  expect(sphereDiff.mean).toBeGreaterThan(10);
  expect(sphereDiff.changed).toBeGreaterThan(0.9 * sphere.length);
  // The sphere's lower half mirrors the bright ground, its upper half the dark sky.
  const lower = sphere.filter(([x, y]) => (at(x, y) as Solid).n[1] < -0.4);
  const upper = sphere.filter(([x, y]) => (at(x, y) as Solid).n[1] > 0.6);
  expect(meanLuma(one, lower) - meanLuma(none, lower)).toBeGreaterThan(meanLuma(one, upper) - meanLuma(none, upper));
  // Everything with reflectivity 0 renders the same in both programs.
  const rest = [...interior(hits, W, H, 'ground', 1), ...interior(hits, W, H, 'box', 1), ...openSky()];
  const rd = diffStats(one, none, rest);
  expect(rd.max, `${rd.changed} non-reflective pixels changed`).toBeLessThanOrEqual(1);
  expect(rd.changed).toBeLessThan(rest.length * 0.001);
});
