import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { cpus, release, totalmem, type } from 'node:os';
import { join } from 'node:path';
import { PRESETS } from '@sdfgraph/presets';
import { encodePng, launchHarness } from '../headless.js';
import { UserError } from '../io.js';
import { writeCullStyleScenes, writeGpuScenes, writeReferenceScenes } from '../bench/gpuExport.js';
import { meshMarkdown, meshOnly, runMeshBench, spliceMeshSection } from '../bench/meshBench.js';
import {
  referenceOnly,
  referencePresets,
  referenceRunOptions,
  runReference,
  writeReference,
} from '../bench/referenceRun.js';
import { gpuStrings } from '../bench/page.js';
import { resultsMarkdown, summarize, type BenchResults } from '../bench/report.js';
import { benchPresets, benchScaling, prepare, tsCompileMedian, type BenchRow, type RunSettings } from '../bench/run.js';
import { largeGraph, scalingScene } from '../bench/scenes.js';
import type { BenchCommandOptions } from './bench.js';

function parseSizes(s: string): [number, number][] {
  return s.split(',').map((part) => {
    const m = /^(\d+)x(\d+)$/.exec(part.trim());
    const w = m ? Number(m[1]) : NaN;
    const h = m ? Number(m[2]) : NaN;
    if (!(w >= 1 && h >= 1 && w <= 4096 && h <= 4096))
      throw new UserError(`--sizes takes WIDTHxHEIGHT[,WIDTHxHEIGHT...] (got "${s}")`);
    return [w, h];
  });
}

function parseCounts(s: string): number[] {
  if (s.trim() === 'none') return [];
  return s.split(',').map((p) => {
    const n = Number(p.trim());
    const side = Math.round(Math.sqrt(n));
    if (!(n >= 1 && n <= 4096 && side * side === n))
      throw new UserError(`--scaling takes square primitive counts, e.g. 16,64,256 (got "${p}")`);
    return n;
  });
}

/** Where a run keeps its rows so far (bench/out/ for the default --out). */
function partialFile(out: string): string {
  return join(out === 'bench' ? join('bench', 'out') : out, 'partial-rows.json');
}

/** `sdfgraph bench`: the benchmark (bench/RESULTS.md says what it measures). Loaded only when bench runs. */
export async function benchCommand(opts: BenchCommandOptions): Promise<number> {
  const quick = !!opts.quick;
  const out = opts.out ?? (quick ? join('bench', 'out', 'quick') : 'bench');
  if (opts.exportGpu !== undefined && opts.exportGpu !== false) {
    const size = parseSizes(opts.sizes ?? '1920x1080')[0];
    const dir = typeof opts.exportGpu === 'string' ? opts.exportGpu : join('bench', 'gpu', 'scenes');
    const files = writeGpuScenes(dir, PRESETS, size);
    process.stdout.write(`wrote ${files.length} scene files for bench/gpu to ${dir}\n`);
    const refDir = join(dir, '..', 'reference');
    const refFiles = writeReferenceScenes(refDir, referencePresets(null), size);
    process.stdout.write(`wrote ${refFiles.length} reference-comparison scene files for bench/gpu to ${refDir}\n`);
    return 0;
  }
  if (opts.cullStyles !== undefined && opts.cullStyles !== false) {
    const size = parseSizes(opts.sizes ?? '1920x1080')[0];
    const dir = typeof opts.cullStyles === 'string' ? opts.cullStyles : join('bench', 'gpu', 'cull');
    const files = writeCullStyleScenes(dir, size, !!opts.counts);
    process.stdout.write(`wrote ${files.length} culling-style scene files for bench/gpu to ${dir}\n`);
    return 0;
  }
  const reference = referenceRunOptions(opts, out);
  if (opts.only === 'reference') return referenceOnly(reference, (line) => process.stdout.write(line + '\n'));
  if (opts.only === 'mesh') return meshOnly(out, (line) => process.stdout.write(line + '\n'), quick);
  const sizes = parseSizes(opts.sizes ?? (quick ? '250x200' : '500x400,1920x1080'));
  const qualitySizes =
    opts.qualitySizes !== undefined
      ? opts.qualitySizes
          .split(',')
          .map((x) => x.trim())
          .filter(Boolean)
      : [`${sizes[0][0]}x${sizes[0][1]}`];
  const wanted = opts.presets ? opts.presets.split(',').map((x) => x.trim()) : null;
  const unknown = wanted?.filter((id) => !PRESETS.some((p) => p.id === id)) ?? [];
  if (unknown.length)
    throw new UserError(`unknown preset ${unknown.join(', ')}; presets: ${PRESETS.map((p) => p.id).join(', ')}`);
  const presets = PRESETS.filter((p) => !wanted || wanted.includes(p.id));
  const counts = parseCounts(opts.scaling ?? (quick ? '16,64' : '16,64,256'));
  const frames = opts.frames !== undefined ? Number(opts.frames) : quick ? 3 : 9;
  if (!(frames >= 1 && frames <= 1000)) throw new UserError(`--frames must be 1..1000 (got "${opts.frames}")`);
  const imageDir = join(out === 'bench' ? join('bench', 'out') : out, 'images');
  if (opts.images) mkdirSync(imageDir, { recursive: true });
  mkdirSync(out, { recursive: true });
  mkdirSync(out === 'bench' ? join('bench', 'out') : out, { recursive: true });

  const log = (line: string) => process.stdout.write(line + '\n');
  const settings: RunSettings = {
    sizes,
    qualitySizes,
    frames,
    tsRuns: quick ? 10 : 40,
    log,
    image: opts.images ? (name, img) => writeFileSync(join(imageDir, `${name}.png`), encodePng(img)) : undefined,
    done:
      opts.resume && existsSync(partialFile(out))
        ? (JSON.parse(readFileSync(partialFile(out), 'utf8')) as BenchRow[])
        : undefined,
    progress: (rows) => writeFileSync(partialFile(out), JSON.stringify(rows, null, 1) + '\n'),
  };
  const runs = quick ? 20 : 100;
  const c500 = tsCompileMedian(largeGraph(500), runs);
  const compile500 = { nodes: 500, runs, medianMs: c500.wallMs, cpuMedianMs: c500.cpuMs };
  log(
    `500-node graph: compileGraph ${c500.wallMs.toFixed(2)} ms wall (median), ${c500.cpuMs.toFixed(2)} ms CPU (mean)`,
  );

  let harness;
  try {
    harness = await launchHarness();
  } catch (e) {
    throw new UserError((e as Error).message);
  }
  try {
    await prepare(harness, presets[0].document);
    const gpu = await gpuStrings(harness.page);
    log(`renderer: ${gpu.renderer}; browser ${harness.browser.version()}`);
    // One preset at a time: if the browser dies (a software renderer can crash on a long frame), it is
    // started again and the preset measured once more; a second failure leaves the preset out.
    const rows: BenchRow[] = [];
    for (const p of presets) {
      for (let attempt = 0; ; attempt++) {
        try {
          rows.push(
            ...(await benchPresets(harness, [{ id: p.id, document: p.document }], {
              ...settings,
              done: [...(settings.done ?? []), ...rows],
              progress: (r) => settings.progress?.([...rows, ...r]),
            })),
          );
          break;
        } catch (e) {
          log(
            `${p.id}: ${(e as Error).message.split('\n')[0]}${attempt === 0 ? '; starting the browser again' : '; left out'}`,
          );
          await harness.close().catch(() => undefined);
          harness = await launchHarness();
          await prepare(harness, presets[0].document);
          if (attempt > 0) break;
        }
      }
    }
    const scaling = await benchScaling(
      harness,
      counts.map((n) => ({ primitives: n, document: scalingScene(n) })),
      sizes[0][0] <= 500 ? sizes[0] : [500, 400],
      settings,
    );
    const cpu = cpus();
    const results: BenchResults = {
      renderer: gpu.renderer,
      vendor: gpu.vendor,
      browser: `Chromium ${harness.browser.version()}`,
      webgl: `${gpu.version}, ${gpu.shadingLanguage}${gpu.gpuTimer ? ', GPU timer queries' : ', no GPU timer (frame = draw + finish, median)'}`,
      machine: {
        cpu: cpu[0]?.model.trim() ?? 'unknown',
        cores: cpu.length,
        memoryGiB: Math.round(totalmem() / 2 ** 30),
        os: `${type()} ${release()}`,
        node: process.version,
      },
      date: new Date().toISOString(),
      quick,
      settings: { sizes: sizes.map(([w, h]) => `${w}x${h}`), qualitySizes, frames, tsRuns: settings.tsRuns },
      rows,
      scaling,
      compile500,
      summary: summarize(rows, scaling, compile500.medianMs),
    };
    writeFileSync(join(out, 'results.json'), JSON.stringify(results, null, 1) + '\n');
    const gpuTable = join('bench', 'gpu', 'results.md');
    const optional = (file: string) => (existsSync(file) ? readFileSync(file, 'utf8') : null);
    const cull = {
      counts: optional(join('bench', 'gpu', 'cull-counts.md')),
      times: optional(join('bench', 'gpu', 'cull.md')),
    };
    let markdown = resultsMarkdown(results, optional(gpuTable), cull);
    if (referencePresets(reference.wanted).length)
      markdown = writeReference(reference, await runReference(harness, reference, log), markdown);
    const mesh = await runMeshBench(log, quick ? 64 : undefined);
    writeFileSync(join(out, 'mesh.json'), JSON.stringify(mesh, null, 1) + '\n');
    markdown = spliceMeshSection(markdown, meshMarkdown(mesh));
    writeFileSync(join(out, 'RESULTS.md'), markdown);
    for (const z of results.summary.sizes)
      log(
        `${z.size}, bounds ${z.bounds ? 'on' : 'off'}: fast/paper evaluations ${z.evalsRatio.toFixed(3)} (paper ` +
          `${z.paperEvalsMean.toFixed(1)}, fast ${z.fastEvalsMean.toFixed(1)})` +
          (z.paperHoles === null
            ? ''
            : `, holes ${z.paperHoles}/${z.fastHoles}, ` +
              `error ${z.paperMeanAbsError?.toFixed(3)}/${z.fastMeanAbsError?.toFixed(3)}`),
      );
    log(`wrote ${join(out, 'results.json')} and ${join(out, 'RESULTS.md')}`);
    return 0;
  } finally {
    await harness.close();
  }
}
