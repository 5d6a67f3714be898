import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { cpus } from 'node:os';
import { join } from 'node:path';
import { PRESETS } from '@sdfgraph/presets';
import { encodePng, launchHarness, type Harness } from '../headless.js';
import { UserError } from '../io.js';
import { gpuStrings } from './page.js';
import { benchReference, REFERENCE_PRESETS } from './reference.js';
import { referenceMarkdown, spliceReferenceSection, type ReferenceResults } from './referenceReport.js';
import { prepare } from './run.js';

/** What `sdfgraph bench --only reference` and the full run need: parsed by the bench command. */
export interface ReferenceRunOptions {
  size: [number, number];
  rounds: number;
  frames: number;
  /** Preset ids to keep (null: every preset with a reference). */
  wanted: string[] | null;
  /** Where reference.json and RESULTS.md go; images under <out>/images (bench/out/images for bench). */
  out: string;
  images: boolean;
}

type Image = { width: number; height: number; data: Uint8Array };

/** Sections that `--only` runs alone. */
export const SECTIONS = ['reference', 'mesh'] as const;

/**
 * The reference comparison's settings from the bench command's flags: the first of --sizes (at most
 * 500 wide in a full run: a software renderer takes seconds per frame; default 500x400, --quick
 * 200x160), --rounds (default 3, --quick 1), --frames (default 3, --quick 1), --presets.
 */
export function referenceRunOptions(
  opts: {
    only?: string;
    rounds?: string;
    frames?: string;
    sizes?: string;
    presets?: string;
    quick?: boolean;
    images?: boolean;
  },
  out: string,
): ReferenceRunOptions {
  if (opts.only !== undefined && !(SECTIONS as readonly string[]).includes(opts.only))
    throw new UserError(`--only takes one of: ${SECTIONS.join(', ')} (got "${opts.only}")`);
  const whole = (flag: string, value: string | undefined, dflt: number, max: number) => {
    const n = value !== undefined ? Number(value) : dflt;
    if (!(Number.isInteger(n) && n >= 1 && n <= max))
      throw new UserError(`${flag} must be a whole number 1..${max} (got "${value}")`);
    return n;
  };
  const first = /^(\d+)x(\d+)/.exec((opts.sizes ?? '').trim());
  const given: [number, number] | null = first ? [Number(first[1]), Number(first[2])] : null;
  const size: [number, number] =
    given && (opts.only === 'reference' || given[0] <= 500) ? given : opts.quick ? [200, 160] : [500, 400];
  if (!(size[0] >= 1 && size[1] >= 1 && size[0] <= 4096 && size[1] <= 4096))
    throw new UserError(`--sizes takes WIDTHxHEIGHT up to 4096x4096 (got "${opts.sizes}")`);
  return {
    size,
    rounds: whole('--rounds', opts.rounds, opts.quick ? 1 : 3, 100),
    frames: whole('--frames', opts.frames, opts.quick ? 1 : 3, 1000),
    wanted: opts.presets ? opts.presets.split(',').map((x) => x.trim()) : null,
    out,
    images: !!opts.images,
  };
}

/** The presets with a hand-written reference, of those wanted (null: all). */
export function referencePresets(wanted: readonly string[] | null) {
  return PRESETS.filter(
    (p) => (REFERENCE_PRESETS as readonly string[]).includes(p.id) && (!wanted || wanted.includes(p.id)),
  );
}

/** Writes each compared image as PNG under the run's image folder (bench/out/images for the default out). */
export function imageWriter(out: string): (name: string, img: Image) => void {
  const dir = join(out === 'bench' ? join('bench', 'out') : out, 'images');
  mkdirSync(dir, { recursive: true });
  return (name, img) => writeFileSync(join(dir, `${name}.png`), encodePng(img));
}

/**
 * Which code the numbers are for: the checkout's commit, and whether the shader template, compiler or
 * renderer had changes not yet committed (null outside a git checkout).
 */
function codeVersion(): string | null {
  try {
    const git = (...args: string[]) =>
      execFileSync('git', args, { encoding: 'utf8', stdio: ['ignore', 'pipe', 'ignore'] }).trim();
    const dirty =
      git('status', '--porcelain', '--', 'shaders', 'packages/compiler/src', 'packages/renderer/src') !== '';
    return `commit ${git('rev-parse', '--short', 'HEAD')}${dirty ? ' with uncommitted changes to the template, compiler or renderer' : ''}`;
  } catch {
    return null;
  }
}

/** The reference comparison in a running harness, with what RESULTS.md says about the run. */
export async function runReference(
  harness: Harness,
  o: ReferenceRunOptions,
  log: (line: string) => void,
): Promise<ReferenceResults> {
  const presets = referencePresets(o.wanted);
  await prepare(harness, presets[0].document);
  const gpu = await gpuStrings(harness.page);
  const cpu = cpus();
  const rows = await benchReference(harness, presets, {
    size: o.size,
    rounds: o.rounds,
    frames: o.frames,
    log,
    image: o.images ? imageWriter(o.out) : undefined,
  });
  for (const p of presets) {
    const [e, s, r] = (['editor', 'shadertoy', 'reference'] as const).map((k) =>
      rows.find((x) => x.preset === p.id && x.kind === k)!,
    );
    log(
      `${p.id}: frame editor / reference ${(e.msPerFrame / r.msPerFrame).toFixed(2)}, shadertoy / reference ` +
        `${(s.msPerFrame / r.msPerFrame).toFixed(2)}; compile + first frame ` +
        `${(e.compileMs / r.compileMs).toFixed(2)}, ${(s.compileMs / r.compileMs).toFixed(2)}; picture difference ` +
        `${e.meanAbsError.toFixed(2)}, ${s.meanAbsError.toFixed(2)} / 255`,
    );
  }
  return {
    renderer: gpu.renderer,
    browser: `Chromium ${harness.browser.version()}`,
    machine: `${cpu[0]?.model.trim() ?? 'unknown CPU'}, ${cpu.length} cores`,
    date: new Date().toISOString(),
    code: codeVersion(),
    settings: { size: `${o.size[0]}x${o.size[1]}`, rounds: o.rounds, frames: o.frames },
    rows,
  };
}

/** Writes reference.json and puts the section into `markdown` (RESULTS.md's text): the new text. */
export function writeReference(o: ReferenceRunOptions, results: ReferenceResults, markdown: string): string {
  writeFileSync(join(o.out, 'reference.json'), JSON.stringify(results, null, 1) + '\n');
  return spliceReferenceSection(markdown, referenceMarkdown(results));
}

/** `sdfgraph bench --only reference`: the reference comparison alone; replaces its section of RESULTS.md and keeps the rest. */
export async function referenceOnly(o: ReferenceRunOptions, log: (line: string) => void): Promise<number> {
  if (!referencePresets(o.wanted).length)
    throw new UserError(
      `no preset with a hand-written reference among ${o.wanted?.join(', ')}; those with one: ${REFERENCE_PRESETS.join(', ')}`,
    );
  mkdirSync(o.out, { recursive: true });
  let harness: Harness;
  try {
    harness = await launchHarness();
  } catch (e) {
    throw new UserError((e as Error).message);
  }
  try {
    const results = await runReference(harness, o, log);
    const file = join(o.out, 'RESULTS.md');
    const before = existsSync(file) ? readFileSync(file, 'utf8') : '# sdfgraph benchmark results\n';
    writeFileSync(file, writeReference(o, results, before));
    log(`wrote ${join(o.out, 'reference.json')} and the reference section of ${file}`);
    return 0;
  } finally {
    await harness.close();
  }
}
