import type { BenchMode } from './modes.js';
import type { BenchRow, ScalingRow } from './run.js';

/** Everything one benchmark run measured: what bench/results.json holds. */
export interface BenchResults {
  /** The browser's WebGL renderer string (unmasked where allowed), e.g. "ANGLE (Google, Vulkan 1.3.0 (SwiftShader ...))". */
  renderer: string;
  vendor: string;
  browser: string;
  webgl: string;
  machine: { cpu: string; cores: number; memoryGiB: number; os: string; node: string };
  date: string;
  quick: boolean;
  settings: { sizes: string[]; qualitySizes: string[]; frames: number; tsRuns: number };
  rows: BenchRow[];
  scaling: ScalingRow[];
  /** compileGraph of a generated 500-node graph: median wall time, mean CPU time. */
  compile500: {
    nodes: number;
    medianMs: number;
    cpuMedianMs: number;
    runs: number;
    /** Why and how it was measured again after the run, if it was. */ remeasured?: string;
  };
  summary: Summary;
}

export interface SizeSummary {
  size: string;
  /** Which rows: both modes with the bounds option off, or both with it on (= off where it does not apply). */
  bounds: boolean;
  presets: number;
  paperEvalsMean: number;
  fastEvalsMean: number;
  /** fastEvalsMean / paperEvalsMean (the goal: at most 0.4). */
  evalsRatio: number;
  /** Largest per-preset fast / paper ratio. */
  worstPresetRatio: number;
  paperMsMean: number;
  fastMsMean: number;
  paperHoles: number | null;
  fastHoles: number | null;
  paperMeanAbsError: number | null;
  fastMeanAbsError: number | null;
  /** Presets where fast has more holes or a larger error than paper. */
  qualityRegressions: string[];
}

export interface Summary {
  sizes: SizeSummary[];
  /** fast evaluations per pixel of the largest scaling scene over the smallest's (goal: at most 3). */
  scalingEvalsRatio: number | null;
  scalingPrimitiveEvalsRatio: number | null;
  scalingMsRatio: number | null;
  /** paper's (a plain union) primitive evaluations per pixel, largest scaling scene over the smallest's. */
  scalingPaperPrimitiveEvalsRatio: number | null;
  /** Median wall time of the 500-node compile (goal: under 10 ms). */
  compile500Ms: number;
}

const mean = (xs: number[]) => (xs.length ? xs.reduce((a, b) => a + b, 0) / xs.length : NaN);
const sumOrNull = (xs: (number | null)[]) =>
  xs.some((x) => x === null) ? null : (xs as number[]).reduce((a, b) => a + b, 0);

/** Aggregates rows per size and bounds setting (both modes alike), plus the scaling ratios. */
export function summarize(rows: BenchRow[], scaling: ScalingRow[], compile500Ms: number): Summary {
  const settings = [...new Set(rows.map((r) => r.size))].flatMap((size) =>
    [false, true].map((bounds) => ({ size, bounds })),
  );
  const sizes = settings.map(({ size, bounds }): SizeSummary => {
    const paper = rows.filter((r) => r.size === size && r.mode === 'paper' && r.bounds === bounds);
    const fast = rows.filter((r) => r.size === size && r.mode === 'fast' && r.bounds === bounds);
    const byPreset = new Map(paper.map((p) => [p.preset, p]));
    const ratios = fast.map((f) => f.evalsPerPixelMean / byPreset.get(f.preset)!.evalsPerPixelMean);
    const regressions = fast
      .filter((f) => {
        const p = byPreset.get(f.preset)!;
        return (
          f.holes !== null &&
          p.holes !== null &&
          f.meanAbsError !== null &&
          p.meanAbsError !== null &&
          (f.holes > p.holes || f.meanAbsError > p.meanAbsError)
        );
      })
      .map((f) => f.preset);
    const pe = mean(paper.map((r) => r.evalsPerPixelMean));
    const fe = mean(fast.map((r) => r.evalsPerPixelMean));
    const pErr = paper.map((r) => r.meanAbsError);
    const fErr = fast.map((r) => r.meanAbsError);
    return {
      size,
      bounds,
      presets: paper.length,
      paperEvalsMean: pe,
      fastEvalsMean: fe,
      evalsRatio: fe / pe,
      worstPresetRatio: Math.max(...ratios),
      paperMsMean: mean(paper.map((r) => r.msPerFrame)),
      fastMsMean: mean(fast.map((r) => r.msPerFrame)),
      paperHoles: sumOrNull(paper.map((r) => r.holes)),
      fastHoles: sumOrNull(fast.map((r) => r.holes)),
      paperMeanAbsError: pErr.some((e) => e === null) ? null : mean(pErr as number[]),
      fastMeanAbsError: fErr.some((e) => e === null) ? null : mean(fErr as number[]),
      qualityRegressions: regressions,
    };
  });
  const ratioOf = (mode: BenchMode, f: (r: ScalingRow) => number) => {
    const rows = scaling.filter((r) => r.mode === mode).sort((a, b) => a.primitives - b.primitives);
    const [first, last] = [rows[0], rows[rows.length - 1]];
    return first && last && first !== last ? f(last) / f(first) : null;
  };
  const ratio = (f: (r: ScalingRow) => number) => ratioOf('fast', f);
  return {
    sizes,
    scalingEvalsRatio: ratio((r) => r.evalsPerPixelMean),
    scalingPrimitiveEvalsRatio: ratio((r) => r.primitiveEvalsPerPixelMean),
    scalingMsRatio: ratio((r) => r.msPerFrame),
    scalingPaperPrimitiveEvalsRatio: ratioOf('paper', (r) => r.primitiveEvalsPerPixelMean),
    compile500Ms,
  };
}

const f1 = (x: number | null) => (x === null || !Number.isFinite(x) ? '–' : x.toFixed(1));
const f2 = (x: number | null) => (x === null || !Number.isFinite(x) ? '–' : x.toFixed(2));
const f3 = (x: number | null) => (x === null || !Number.isFinite(x) ? '–' : x.toFixed(3));
const yes = (ok: boolean) => (ok ? 'yes' : '**no**');

/** bench/RESULTS.md: the tables, the machine, and the paper-vs-fast summary. `gpu` is bench/gpu's own table, if any. */
export function resultsMarkdown(
  r: BenchResults,
  gpu: string | null,
  cull: { counts: string | null; times: string | null } = { counts: null, times: null },
): string {
  const out: string[] = [];
  const s = r.summary;
  out.push('# sdfgraph benchmark results', '');
  out.push(
    `Written by \`npm run bench\` (\`sdfgraph bench${r.quick ? ' --quick' : ''}\`) on ${r.date}. Raw numbers: [results.json](results.json).`,
    '',
  );
  out.push('| | |', '|---|---|');
  out.push(
    `| machine | ${r.machine.cpu}, ${r.machine.cores} cores, ${r.machine.memoryGiB} GiB, ${r.machine.os}, Node ${r.machine.node} |`,
  );
  out.push(`| browser | ${r.browser} (headless, ${r.webgl}) |`);
  out.push(`| GPU renderer | ${r.renderer} (vendor: ${r.vendor}) |`);
  out.push('');
  out.push('## Paper vs fast', '');
  out.push(
    '`paper` is the 2012 method (classic mode: step factor 0.7, fixed epsilon 0.001, one bounding sphere, ' +
      "central-difference normals, shadow steps of 0.7 f within [0.005, 0.5]); `fast` is sdfgraph's default march. " +
      'Both draw the same effects with the same settings. Evaluations are exact counts of `sdScene` calls per ' +
      'pixel (primary march, normals, shadow, AO, SSS, reflections; `sceneMaterial` calls are not counted). Holes ' +
      'and error are against a reference render (plain sphere tracing at half the safe step, epsilon 1e-5, 4096 ' +
      'steps, the whole field marched). Each line compares both modes with the same bounds setting: `on` is the ' +
      "paper's full method (its bounding volume, section 3.3.3: around the objects, the ground plane met by ray " +
      "intersection) against sdfgraph's default (`auto` is on wherever a bound exists).",
    '',
  );
  out.push(
    '| size | bounds | presets | paper evals/px | fast evals/px | fast / paper (goal <= 0.4) | worst preset | ' +
      'paper ms | fast ms | holes paper / fast | error paper / fast | fast worse than paper in |',
  );
  out.push('|---|---|---|---|---|---|---|---|---|---|---|---|');
  for (const z of s.sizes) {
    const q = z.paperHoles === null ? '–' : `${z.paperHoles} / ${z.fastHoles}`;
    const e = z.paperMeanAbsError === null ? '–' : `${f3(z.paperMeanAbsError)} / ${f3(z.fastMeanAbsError)}`;
    out.push(
      `| ${z.size} | ${z.bounds ? 'on' : 'off'} | ${z.presets} | ${f1(z.paperEvalsMean)} | ${f1(z.fastEvalsMean)}` +
        ` | ${f3(z.evalsRatio)} (${yes(z.evalsRatio <= 0.4)}) | ${f3(z.worstPresetRatio)} | ${f1(z.paperMsMean)} | ` +
        `${f1(z.fastMsMean)} | ${q} | ${e} | ` +
        `${z.paperHoles === null ? '–' : z.qualityRegressions.join(', ') || 'none'} |`,
    );
  }
  out.push('');
  const sc = s.scalingPrimitiveEvalsRatio;
  out.push(
    `Scaling (fast, largest over smallest scene): ${f2(sc)}x the primitive evaluations per pixel, the work of ` +
      `the distance function (goal <= 3: ${sc === null ? '–' : yes(sc <= 3)}; paper's plain union: ` +
      `${f2(s.scalingPaperPrimitiveEvalsRatio)}x), ${f2(s.scalingEvalsRatio)}x the evaluations per pixel, ` +
      `${f2(s.scalingMsRatio)}x the frame time in this renderer (see the scaling section; the GPU table below has ` +
      `GPU times).`,
  );
  out.push(
    `A ${r.compile500.nodes}-node graph compiles (compileGraph, TypeScript) in ${f2(r.compile500.medianMs)} ms ` +
      `(median wall time of ${r.compile500.runs} runs; goal < 10 ms: ${yes(r.compile500.medianMs < 10)}); the ` +
      `process's CPU time is ${f2(r.compile500.cpuMedianMs)} ms per run (mean, garbage-collector threads included)` +
      `${r.compile500.remeasured ? `; measured ${r.compile500.remeasured}` : ''}.`,
    '',
  );
  out.push(
    'Frame times here come from a software rasterizer on shared CPU cores and are noisy; the evaluation counts ' +
      'are exact and the same on any GPU. The native GPU benchmark below has real GPU times. Shader compile ms is ' +
      'the first render of a new shader minus the same render again: the drivers do their work at the first draw ' +
      '(ANGLE builds the pipeline there), not in compileShader and linkProgram. Paper and fast share one shader ' +
      '(the mode is a uniform).',
    '',
  );
  for (const size of r.settings.sizes) {
    out.push(`## Presets at ${size}`, '');
    out.push(
      '| preset | mode | bounds | evals/px mean | p95 | max | ms/frame | shader compile ms | TS compile ms (CPU) | holes | mean abs error |',
    );
    out.push('|---|---|---|---|---|---|---|---|---|---|---|');
    for (const row of r.rows.filter((x) => x.size === size)) {
      const b = row.bounds ? (row.boundsApplies ? 'on' : 'on (unbounded: = off)') : 'off';
      out.push(
        `| ${row.preset} | ${row.mode} | ${b} | ${f1(row.evalsPerPixelMean)} | ${row.evalsPerPixelP95} | ` +
          `${row.evalsPerPixelMax} | ${f1(row.msPerFrame)} | ${f1(row.compileMs)} | ${f2(row.tsCompileMs)} (` +
          `${f2(row.tsCompileCpuMs)}) | ${row.holes ?? '–'} | ${f3(row.meanAbsError)} |`,
      );
    }
    out.push('');
  }
  out.push('## Scaling', '');
  out.push(
    'Unions of 16, 64 and 256 shapes over the same area, in Morton order (packages/cli/src/bench/scenes.ts), ' +
      'bounds on, compiled baked (hundreds of shapes have more params than a fragment shader may have uniforms). ' +
      "Paper mode evaluates every child (one bounding sphere only); fast uses the compiler's culling (rounded " +
      'boxes around groups of four, nearest first, lazy in the march and shadows), so its primitive evaluations ' +
      'per scene evaluation stay small.',
    '',
  );
  out.push('| primitives | mode | size | evals/px mean | p95 | primitive evals/px | ms/frame | TS compile ms (CPU) |');
  out.push('|---|---|---|---|---|---|---|---|');
  for (const row of r.scaling)
    out.push(
      `| ${row.primitives} | ${row.mode} | ${row.size} | ${f1(row.evalsPerPixelMean)} | ${row.evalsPerPixelP95} ` +
        `| ${f1(row.primitiveEvalsPerPixelMean)} | ${f1(row.msPerFrame)} | ${f2(row.tsCompileMs)} (` +
        `${f2(row.tsCompileCpuMs)}) |`,
    );
  out.push('');
  const largest = Math.max(...r.scaling.map((x) => x.primitives));
  const [paper, fast] = (['paper', 'fast'] as const).map((m) =>
    r.scaling.find((x) => x.primitives === largest && x.mode === m),
  );
  if (paper && fast && paper.msPerFrame < fast.msPerFrame) {
    out.push(
      `In this renderer paper's plain union draws the ${largest}-shape scene faster than fast's culling (` +
        `${f1(paper.msPerFrame)} against ${f1(fast.msPerFrame)} ms) although it evaluates ` +
        `${f1(paper.primitiveEvalsPerPixelMean / fast.primitiveEvalsPerPixelMean)}x the primitives: a software ` +
        `rasterizer runs a group of pixels in lock-step SIMD lanes and executes both sides of every branch with ` +
        `the lanes masked, so a skipped subtree costs as much as an evaluated one and the culling tests come on ` +
        `top. A GPU jumps over a branch that none of a warp's threads takes; the GPU table below has its times.`,
      '',
    );
  }
  out.push('## How the fast march saves work', '');
  out.push(
    'Details in shaders/raymarch/README.md. Per shaded point the paper spends 6 evaluations on the normal, 5 on ' +
      'AO and a shadow march of small steps; fast mode:',
    '',
  );
  out.push(
    '- takes full safe steps away from the parts whose distance is only a bound (a sphere around them, ' +
      "`PackedUniforms.slowBound`), instead of the scene-wide 1 / Lipschitz factor or the paper's 0.7;",
  );
  out.push(
    '- over-relaxes each step by 2 / (1 + slope) of the last two samples (Keinert et al. 2014 with Bálint and ' +
      'Valasek 2018), capped at 1.5, with the overlap fallback;',
  );
  out.push(
    '- meets a ground plane (a plane child of the root union) by ray intersection and marches only the objects ' +
      '(`sdObjects`), so rays to open ground take no steps closing in on it; with a bound, rays that miss the ' +
      "objects' sphere take none at all;",
  );
  out.push("- takes the ground plane's own normal where a ray meets the split-off plane (no evaluations);");
  out.push(
    "- takes tetrahedral normals (4 evaluations, central-difference accuracy) and a finer hit epsilon (0.0005 against the paper's 0.001);",
  );
  out.push(
    '- skips the shadow march where the surface faces away from the light (the shadow multiplies nothing there);',
  );
  out.push(
    "- evaluates one point along the normal (AO's outermost sample) whose empty ball lets AO stop early when the " +
      'Lipschitz bound shows the remaining samples cannot change it, starts the soft shadow where the ball can no ' +
      'longer prove k f / t >= 1, and starts reflected rays where they leave it;',
  );
  out.push(
    "- marches shadows with full safe steps and Aaltonen's closest-approach estimate, over-relaxed only where " +
      'the two spheres prove the step cannot lower the penumbra.',
  );
  out.push('');
  out.push(
    'The pixel-cone epsilon (Keinert et al. 2014) is implemented but off by default: it saves another ~25% of ' +
      'the evaluations but grows every silhouette by half a pixel, which raises the error against the reference ' +
      'ten-fold.',
    '',
  );
  out.push('## Notes', '');
  const smoothing = new Map<number, string[]>();
  for (const row of r.rows.filter((x) => x.referenceSmoothing !== undefined && x.mode === 'paper' && !x.bounds))
    smoothing.set(row.referenceSmoothing!, [...(smoothing.get(row.referenceSmoothing!) ?? []), row.preset]);
  if (smoothing.size > 1)
    out.push(
      `- The reference stepped ` +
        `${[...smoothing.entries()].map(([k, v]) => `${k} of the safe distance for ${v.join(', ')}`).join('; ')} ` +
        `(the run was resumed with a cheaper reference to finish in time).`,
    );
  out.push(
    '- Every preset has a ground plane; its bounding sphere holds the objects, the plane being met by ray ' +
      'intersection. Paper mode marches the whole field with bounds off, as the paper does without its bounding ' +
      'volume. A preset whose objects are unbounded (infinite repetition) has `bounds on` rows that repeat the ' +
      'bounds-off measurement (marked).',
  );
  if (r.settings.sizes.some((z) => z !== '500x400'))
    out.push(
      '- Frame times above 500x400 in the browser are from one or two frames (a software frame takes seconds); ' +
        'the native GPU table below has real 1080p times.',
    );
  else
    out.push(
      '- This browser run measured 500x400 only (a software 1920x1080 frame of the fractal presets takes ' +
        'minutes); the native GPU table below has 1920x1080 evaluations and times for every preset.',
    );
  const native = r.scaling.find((x) => (x as { source?: string }).source);
  if (native)
    out.push(
      `- The scaling rows come from the ${(native as { source?: string }).source}: the browser's software ` +
        `renderer loses its WebGL context on the 256-shape shader (inlined at a dozen call sites). Same shaders ` +
        `and exact counts; p95 not measured there.`,
    );

  if (!native && r.scaling.length < 6)
    out.push(
      '- Scaling rows missing above lost the WebGL context in the software renderer (the 256-shape shader is too ' +
        'large for it); the native GPU table has all three sizes, with primitive evaluations in the `-primitives` ' +
        'rows.',
    );
  out.push('');
  out.push('## Native GPU benchmark (bench/gpu)', '');
  out.push(
    gpu ? gpu.trim() : 'Not run yet: `bash bench/gpu/run.sh` on a machine with a GPU (see bench/gpu/README.md).',
  );
  out.push('');
  if (cull.counts || cull.times) {
    out.push('## Culling styles (bench/gpu/cull)', '');
    out.push(
      'The scaling scenes in fast mode with each culling style of `CULL_STYLES` ' +
        '(packages/cli/src/bench/gpuExport.ts; `sdfgraph bench --cull-styles`): `nearest` is what the compiler ' +
        'ships (groups of four children under rounded boxes, visited nearest first in a loop, and lazy: in the ' +
        "march and shadows a group far enough away counts as its box's distance); `nearest-exact` is the same " +
        'without the lazy part, `nearest-spheres` bounds groups by spheres (and is not lazy); `nearest-leaves8` ' +
        'puts eight children in each lowest group; `fixed` tests each child in order with plain branches; `none` ' +
        "is the plain union. The exact styles draw the plain union's pixels, the lazy ones within one level of 255 " +
        'in under 1% of them (tests/visual/marching.spec.ts). Evaluation counts are exact and ' +
        'renderer-independent; frame times mean something only on a GPU.',
      '',
    );
    if (cull.counts) out.push(cullCountsTable(cull.counts), '');
    if (cull.times) out.push('GPU frame times:', '', cull.times.trim(), '');
  }
  return out.join('\n');
}

/**
 * The culling-style counts (bench/gpu/cull-counts.md, sdfbench's table of the counting builds) as one
 * row per style: scene evaluations, primitive evaluations and culling-bound distances per pixel for
 * each scene size, and how the work (primitives plus bounds) grows.
 */
export function cullCountsTable(md: string): string {
  const counts = new Map<string, Map<string, number>>();
  const sizes = new Set<number>();
  for (const line of md.split('\n')) {
    const cells = line.split('|').map((c) => c.trim());
    const m = /^cull-(\d+)-(.+?)(-primitives|-bounds)?$/.exec(cells[1] ?? '');
    const value = Number(cells[6]);
    if (!m || !Number.isFinite(value)) continue;
    sizes.add(Number(m[1]));
    const style = counts.get(m[2]) ?? new Map<string, number>();
    style.set(`${m[1]}${m[3] ?? ''}`, value);
    counts.set(m[2], style);
  }
  const ns = [...sizes].sort((a, b) => a - b);
  const [small, large] = [ns[0], ns[ns.length - 1]];
  const header = [
    'style',
    ...ns.map((n) => `evaluations/px ${n}`),
    ...ns.map((n) => `primitives/px ${n}`),
    ...ns.map((n) => `bounds/px ${n}`),
    `primitives ${large} / ${small}`,
    `primitives + bounds ${large} / ${small}`,
  ];
  const rows = [...counts].map(([style, c]) => {
    const at = (key: string) => c.get(key) ?? NaN;
    const work = (n: number) => at(`${n}-primitives`) + at(`${n}-bounds`);
    return [
      style,
      ...ns.map((n) => f1(at(`${n}`))),
      ...ns.map((n) => f1(at(`${n}-primitives`))),
      ...ns.map((n) => f1(at(`${n}-bounds`))),
      f2(at(`${large}-primitives`) / at(`${small}-primitives`)),
      f2(work(large) / work(small)),
    ];
  });
  const gpuName = md
    .split('\n')[0]
    .replace(/^GPU: /, '')
    .replace(/\. .*$/, '');
  const intro =
    `Exact counts from ${gpuName}, at ${/(\d+x\d+)/.exec(md)?.[1] ?? '?'}: scene evaluations, primitive evaluations ` +
    'and culling-bound distances (sphere or rounded box) per pixel, over every scene evaluation of the pixel.';
  return [
    intro,
    '',
    `| ${header.join(' | ')} |`,
    `|${header.map(() => '---').join('|')}|`,
    ...rows.map((r) => `| ${r.join(' | ')} |`),
  ].join('\n');
}
