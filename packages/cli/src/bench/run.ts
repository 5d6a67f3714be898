import { compileGraph, type CompileResult } from '@sdfgraph/compiler';
import type { SceneDocument } from '@sdfgraph/graph';
import { DEFAULT_RENDER_OPTIONS, type RenderOptions } from '@sdfgraph/renderer';
import type { Harness, RenderedImage, RenderRequest } from '../headless.js';
import { bakedScene, compileScaling, countingScene, plainScene } from './instrument.js';
import { boundsOption, hitMaskOptions, MODE_OPTIONS, REFERENCE_OPTIONS, type BenchMode } from './modes.js';
import { timeFrames, type FrameTiming } from './page.js';
import { countStats, hitMask, holes, meanAbsError, median, type CountStats } from './stats.js';

/** One scene at one size, in one mode, bounds off or on. */
export interface BenchRow {
  preset: string;
  size: string;
  mode: BenchMode;
  bounds: boolean;
  /** False when the scene has no bounding sphere (unbounded): then bounds on measures the same as off. */
  boundsApplies: boolean;
  evalsPerPixelMean: number;
  evalsPerPixelP95: number;
  evalsPerPixelMax: number;
  msPerFrame: number;
  timer: FrameTiming['timer'];
  /** Shader compile + link + pipeline of the scene's colour shader in the browser (its first render minus a second), ms. */
  compileMs: number | null;
  /** compileGraph (TypeScript) median, ms: wall time and CPU time. */
  tsCompileMs: number;
  tsCompileCpuMs: number;
  /** Pixels whose primary ray hits here and misses in the reference, or the reverse (null: not measured at this size). */
  holes: number | null;
  /** Mean absolute difference from the reference colour image, per RGB byte (0..255). */
  meanAbsError: number | null;
  /** The reference's step fraction (REFERENCE_OPTIONS.smoothing) when holes and error were measured. */
  referenceSmoothing?: number;
}

export interface ScalingRow {
  primitives: number;
  mode: BenchMode;
  bounds: boolean;
  size: string;
  msPerFrame: number;
  evalsPerPixelMean: number;
  evalsPerPixelP95: number;
  /** Primitive evaluations per pixel inside those scene evaluations (culling bounds cut these). */
  primitiveEvalsPerPixelMean: number;
  tsCompileMs: number;
  tsCompileCpuMs: number;
}

export interface BenchScene {
  id: string;
  document: SceneDocument;
}

export interface RunSettings {
  sizes: [number, number][];
  /** Sizes (as "WxH") at which holes and error are measured against a reference. */
  qualitySizes: string[];
  /** Frames timed at 500 x 400; larger sizes time proportionally fewer (at least 2). */
  frames: number;
  /** compileGraph runs for the TypeScript median. */
  tsRuns: number;
  log: (line: string) => void;
  /** Called with each image the run renders (for --images). */
  image?: (name: string, img: RenderedImage) => void;
  /** Called with the rows so far after each preset (a long run leaves its partial results behind). */
  progress?: (rows: readonly BenchRow[]) => void;
  /** Rows of an interrupted run with the same settings (--resume): their presets are not measured again. */
  done?: readonly BenchRow[];
}

const sizeName = ([w, h]: [number, number]) => `${w}x${h}`;

const WARM_UP_RUNS = 20;

/**
 * compileGraph(doc) over `runs` runs (after WARM_UP_RUNS, so that V8 has optimized the compiler, as it
 * has in an editing session): the median wall time, and the mean CPU time of the process, which
 * waiting for a core on a shared machine does not inflate.
 */
export function tsCompileMedian(doc: unknown, runs: number): { wallMs: number; cpuMs: number } {
  for (let i = 0; i < WARM_UP_RUNS; i++) compileGraph(doc);
  const wall: number[] = [];
  const c0 = process.cpuUsage();
  for (let i = 0; i < runs; i++) {
    const t0 = performance.now();
    compileGraph(doc);
    wall.push(performance.now() - t0);
  }
  // CPU time is accounted in scheduler ticks, too coarse for one run: the mean over all runs.
  const c = process.cpuUsage(c0);
  return { wallMs: median(wall), cpuMs: (c.user + c.system) / 1000 / runs };
}

/** Timed frames at a size: `frames` at 500 x 400, proportionally fewer above (a software renderer takes seconds per large frame). */
function framesFor(settings: RunSettings, [w, h]: [number, number]): number {
  return Math.max(1, Math.round((settings.frames * 500 * 400) / (w * h)));
}

/** Renders and remembers whether a compile happened, so that compile times can be read after. */
async function render(h: Harness, req: RenderRequest): Promise<RenderedImage> {
  return h.render({ time: 0, samples: 1, ...req });
}

/**
 * Measures every preset at every size in both modes, bounds off and on: evaluation counts (exact),
 * frame time, compile times, and at the quality sizes holes and error against the reference.
 */
export async function benchPresets(h: Harness, scenes: readonly BenchScene[], s: RunSettings): Promise<BenchRow[]> {
  const rows: BenchRow[] = [];
  for (const scene of scenes) {
    const earlier = s.done?.filter((r) => r.preset === scene.id) ?? [];
    if (earlier.filter((r) => s.sizes.some((z) => sizeName(z) === r.size)).length === s.sizes.length * 4) {
      rows.push(...earlier);
      s.log(`${scene.id}: kept from the interrupted run`);
      continue;
    }
    const doc = scene.document;
    const result: CompileResult = compileGraph(doc);
    if (!result.ok) throw new Error(`preset ${scene.id} does not compile`);
    const ts = tsCompileMedian(doc, s.tsRuns);
    const boundsApplies = result.bounded || !!result.packUniforms(doc, 0).sceneBound;
    const maxDistance = DEFAULT_RENDER_OPTIONS.maxDistance;
    const configs = (['paper', 'fast'] as const).flatMap((mode) => [false, true].map((bounds) => ({ mode, bounds })));
    const measured = configs.filter((c) => boundsApplies || !c.bounds);
    const opts = (c: { mode: BenchMode; bounds: boolean }, extra: Partial<RenderOptions> = {}) => ({
      ...MODE_OPTIONS[c.mode],
      ...boundsOption(c.bounds),
      ...extra,
    });
    const t0 = Date.now();

    // Colour shader: images for the error, hit masks, frame times.
    const partial = new Map<string, Partial<BenchRow>>();
    let compileMs: number | null = null;
    for (const size of s.sizes) {
      const quality = s.qualitySizes.includes(sizeName(size));
      let reference: { color: RenderedImage; mask: Uint8Array } | null = null;
      if (quality) {
        // The reference first: it needs its own shader (4096-step cap).
        const ref = plainScene(result, doc);
        const camera = doc.camera;
        const color = await render(h, { scene: ref, camera, size, options: REFERENCE_OPTIONS });
        const depth = await render(h, {
          scene: ref,
          camera,
          size,
          options: { ...REFERENCE_OPTIONS, ...hitMaskOptions(maxDistance) },
        });
        s.image?.(`${scene.id}.${sizeName(size)}.reference`, color);
        reference = { color, mask: hitMask(depth) };
      }
      for (const c of measured) {
        const started = performance.now();
        const img = await render(h, { doc, size, options: opts(c) });
        if (img.compiled) {
          // The driver's real work (ANGLE builds the pipeline, SwiftShader its code) comes with the
          // first draw, not with compileShader / linkProgram: the first request's time minus that of
          // the same request again (same draw, readback and transfer, no compile).
          const first = performance.now() - started;
          const again = performance.now();
          await render(h, { doc, size, options: opts(c) });
          compileMs = Math.max(0, first - (performance.now() - again));
        }
        const timing = await timeFrames(h.page, framesFor(s, size));
        const row: Partial<BenchRow> = {
          msPerFrame: timing.medianMs,
          timer: timing.timer,
          holes: null,
          meanAbsError: null,
        };
        if (reference) {
          s.image?.(`${scene.id}.${sizeName(size)}.${c.mode}${c.bounds ? '.bounds' : ''}`, img);
          const depth = await render(h, { doc, size, options: opts(c, hitMaskOptions(maxDistance)) });
          row.meanAbsError = meanAbsError(img, reference.color);
          row.holes = holes(hitMask(depth), reference.mask);
          row.referenceSmoothing = REFERENCE_OPTIONS.smoothing;
        }
        partial.set(`${sizeName(size)}/${c.mode}/${c.bounds}`, row);
      }
    }

    // Counting shader: exact evaluations per pixel.
    for (const size of s.sizes) {
      for (const c of measured) {
        const stats: CountStats = countStats(await render(h, { doc, size, options: opts(c, { countEvals: true }) }));
        const key = `${sizeName(size)}/${c.mode}/${c.bounds}`;
        Object.assign(partial.get(key)!, {
          evalsPerPixelMean: stats.mean,
          evalsPerPixelP95: stats.p95,
          evalsPerPixelMax: stats.max,
        });
      }
    }

    for (const size of s.sizes) {
      for (const c of configs) {
        const key = `${sizeName(size)}/${c.mode}/${boundsApplies ? c.bounds : false}`;
        rows.push({
          preset: scene.id,
          size: sizeName(size),
          mode: c.mode,
          bounds: c.bounds,
          boundsApplies,
          compileMs,
          tsCompileMs: ts.wallMs,
          tsCompileCpuMs: ts.cpuMs,
          ...(partial.get(key) as Omit<
            BenchRow,
            'preset' | 'size' | 'mode' | 'bounds' | 'boundsApplies' | 'compileMs' | 'tsCompileMs' | 'tsCompileCpuMs'
          >),
        });
      }
    }
    const fast = rows.filter((r) => r.preset === scene.id && r.mode === 'fast' && !r.bounds);
    const paper = rows.filter((r) => r.preset === scene.id && r.mode === 'paper' && !r.bounds);
    s.progress?.(rows);
    s.log(
      `${scene.id}: evals/pixel paper ${paper.map((r) => r.evalsPerPixelMean.toFixed(1)).join(' / ')}, fast ` +
        `${fast.map((r) => r.evalsPerPixelMean.toFixed(1)).join(' / ')} (${((Date.now() - t0) / 1000).toFixed(0)} ` +
        `s)`,
    );
  }
  return rows;
}

/**
 * The scaling scenes in both modes at one size (bounds on: they are bounded). They are compiled
 * baked (params as literals), since hundreds of shapes need more params than a fragment shader may
 * have uniforms; paper mode is compiled without culling bounds (a plain union inside the paper's
 * one bounding sphere).
 */
export async function benchScaling(
  h: Harness,
  scenes: readonly { primitives: number; document: SceneDocument }[],
  size: [number, number],
  s: RunSettings,
): Promise<ScalingRow[]> {
  const rows: ScalingRow[] = [];
  for (const { primitives, document: doc } of scenes) {
    const ts = tsCompileMedian(doc, Math.max(3, Math.round(s.tsRuns / 4)));
    for (const mode of ['paper', 'fast'] as const) {
      const baked = compileScaling(doc, mode);
      if (!baked.ok) throw new Error(`scaling scene ${primitives} does not compile`);
      const options = { ...MODE_OPTIONS[mode], ...boundsOption(true) };
      const camera = doc.camera;
      const img = await render(h, { scene: bakedScene(baked, doc), camera, size, options });
      s.image?.(`scaling-${primitives}.${mode}`, img);
      // SwiftShader can lose the context on the largest scenes (the shader inlines the scene at a dozen
      // call sites); such a row is left out and the page's renderer replaced.
      if (await contextLost(h)) {
        s.log(
          `scaling ${primitives} ${mode}: the WebGL context was lost (the shader is too large for this renderer); left out`,
        );
        await h.page.evaluate(() => (globalThis as unknown as { sdfgraph: { reset(): void } }).sdfgraph.reset());
        continue;
      }
      const timing = await timeFrames(h.page, framesFor(s, size));
      const evals = countStats(
        await render(h, { scene: bakedScene(baked, doc), camera, size, options: { ...options, countEvals: true } }),
      );
      const prims = countStats(
        await render(h, {
          scene: countingScene(baked, doc, 0),
          camera,
          size,
          options: { ...options, countEvals: true },
        }),
      );
      if (await contextLost(h)) {
        s.log(`scaling ${primitives} ${mode}: the WebGL context was lost while counting; left out`);
        await h.page.evaluate(() => (globalThis as unknown as { sdfgraph: { reset(): void } }).sdfgraph.reset());
        continue;
      }
      rows.push({
        primitives,
        mode,
        bounds: true,
        size: sizeName(size),
        msPerFrame: timing.medianMs,
        evalsPerPixelMean: evals.mean,
        evalsPerPixelP95: evals.p95,
        primitiveEvalsPerPixelMean: prims.mean,
        tsCompileMs: ts.wallMs,
        tsCompileCpuMs: ts.cpuMs,
      });
      s.log(
        `scaling ${primitives} ${mode}: ${evals.mean.toFixed(1)} evaluations, ${prims.mean.toFixed(1)} primitive ` +
          `evaluations per pixel, ${timing.medianMs.toFixed(1)} ms`,
      );
    }
  }
  return rows;
}

async function contextLost(h: Harness): Promise<boolean> {
  return h.page.evaluate(
    () =>
      (globalThis as unknown as { sdfgraph: { current(): { gl: { isContextLost(): boolean } } | null } }).sdfgraph
        .current()
        ?.gl.isContextLost() ?? false,
  );
}

/** One small render first, so that the page has its renderer (for the GPU strings). */
export async function prepare(h: Harness, doc: SceneDocument): Promise<void> {
  await render(h, { doc, size: [8, 8] });
}
