import { existsSync, readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { compileGraph } from '@sdfgraph/compiler';
import type { SceneDocument } from '@sdfgraph/graph';
import { documentUniforms } from '@sdfgraph/renderer';
import type { Harness, RenderedImage } from '../headless.js';
import { timeFrames } from './page.js';
import { rawFirstFrame, rawImage, rawTimeFrames, shadertoyWebgl2 } from './rawShader.js';
import { meanAbsError, median, type Rgba } from './stats.js';

/**
 * The reference comparison: each preset's editor shader (what the renderer assembles and draws by
 * default), its shadertoy export (`sdfgraph compile --target shadertoy`) and a shader written by hand
 * (bench/reference/<preset>.glsl), timed in the same browser, interleaved, best of several rounds.
 */

/** Presets that have a hand-written reference. */
export const REFERENCE_PRESETS = ['paper-menger', 'mandelbulb', 'csg-showcase'] as const;

/** The three shaders of a preset that the comparison draws. */
export type ReferenceKind = 'editor' | 'shadertoy' | 'reference';
export const REFERENCE_KINDS: readonly ReferenceKind[] = ['editor', 'shadertoy', 'reference'];

/** One preset's measurements of one kind of shader. */
export interface ReferenceRow {
  preset: string;
  kind: ReferenceKind;
  size: string;
  /** The lowest over the rounds of each round's median frame, ms. */
  msPerFrame: number;
  /** Every round's median frame, ms. */
  roundMs: number[];
  /**
   * A new shader's first frame minus the same frame again, ms: the median over the rounds (not the
   * lowest: on a loaded machine one slow frame can bring a round's difference to 0).
   */
  compileMs: number;
  roundCompileMs: number[];
  /** Mean absolute difference from the reference's picture per RGB byte (0..255); 0 for the reference. */
  meanAbsError: number;
}

export interface ReferenceSettings {
  size: [number, number];
  /** Interleaved rounds; each number is the best of them. */
  rounds: number;
  /** Frames timed per round. */
  frames: number;
  log: (line: string) => void;
  /** Called with each kind's picture of each preset (round 0). */
  image?: (name: string, img: Rgba) => void;
}

/** bench/reference/, found by walking up from this module (works from src/, dist/ and bundles). */
export function referenceDir(): string {
  let dir = dirname(fileURLToPath(import.meta.url));
  for (let i = 0; i < 8; i++) {
    if (existsSync(join(dir, 'bench', 'reference'))) return join(dir, 'bench', 'reference');
    const parent = dirname(dir);
    if (parent === dir) break;
    dir = parent;
  }
  throw new Error(
    'bench/reference/ not found above packages/cli: the reference comparison runs from a checkout of the repository',
  );
}

/** The hand-written Shadertoy source (a mainImage) of a preset. */
export function referenceSource(id: string): string {
  const file = join(referenceDir(), `${id}.glsl`);
  if (!existsSync(file)) throw new Error(`no hand-written reference for ${id} (${file})`);
  return readFileSync(file, 'utf8');
}

/** The preset's shadertoy export as the compiler writes it now, its saved camera and render options baked in. */
export function shadertoyExport(doc: SceneDocument): string {
  const r = compileGraph(doc, { target: 'shadertoy', templateUniforms: documentUniforms(doc) });
  if (!r.ok) throw new Error(`the shadertoy export of ${doc.name ?? 'a preset'} does not compile`);
  return r.code;
}

const sizeName = ([w, h]: [number, number]) => `${w}x${h}`;

interface Measured {
  ms: number;
  compileMs: number;
  image: Rgba;
}

/**
 * The editor's shader through the harness, with the renderer's default (fast, colour) options. The
 * step cap, a compile-time loop bound far above the 128 steps any march takes, differs each round, so
 * that each round compiles a new program (same picture) instead of reusing a cached one. (The
 * response's `compiled` flag says only whether the scene changed; a new cap recompiles without it.)
 */
async function measureEditor(
  h: Harness,
  doc: SceneDocument,
  size: [number, number],
  round: number,
  frames: number,
): Promise<Measured> {
  const req = { doc, size, time: 0, samples: 1, options: { maxStepsCap: 1023 - round } };
  const started = performance.now();
  const image: RenderedImage = await h.render(req);
  const first = performance.now() - started;
  // The first request's time minus that of the same request again (same draw, readback and transfer, no compile).
  const again = performance.now();
  await h.render(req);
  const compileMs = Math.max(0, first - (performance.now() - again));
  const timing = await timeFrames(h.page, frames);
  return { ms: timing.medianMs, compileMs, image };
}

/** A Shadertoy-style shader on the page's raw canvas; `nonce` makes its text unique to the round. */
async function measureRaw(
  h: Harness,
  source: string,
  size: [number, number],
  nonce: number,
  frames: number,
): Promise<Measured> {
  const first = await rawFirstFrame(h.page, shadertoyWebgl2(source, nonce), size);
  const samples = await rawTimeFrames(h.page, frames);
  // The frame without the compile: the same frame again, or the timed frames' median where that is
  // lower (on a loaded machine one frame can take longer than the first frame and its compile did).
  const frame = Math.min(first.againMs, median(samples));
  return { ms: median(samples), compileMs: Math.max(0, first.firstMs - frame), image: await rawImage(h.page) };
}

/**
 * Measures each preset's three shaders at one size: `rounds` rounds, each drawing every preset's
 * editor, shadertoy and reference shader in an order that rotates per round, so that none is always
 * first after another preset's compile. Returns a row per preset and kind.
 */
export async function benchReference(
  h: Harness,
  presets: readonly { id: string; document: SceneDocument }[],
  s: ReferenceSettings,
): Promise<ReferenceRow[]> {
  const sources = presets.map((p) => ({
    ...p,
    shadertoy: shadertoyExport(p.document),
    reference: referenceSource(p.id),
  }));
  const results = new Map<string, Measured[]>();
  const images = new Map<string, Rgba>();
  for (let round = 0; round < s.rounds; round++) {
    for (const [pi, p] of sources.entries()) {
      for (let k = 0; k < REFERENCE_KINDS.length; k++) {
        const kind = REFERENCE_KINDS[(k + round + pi) % REFERENCE_KINDS.length];
        const nonce = round * REFERENCE_KINDS.length + k;
        const m =
          kind === 'editor'
            ? await measureEditor(h, p.document, s.size, round, s.frames)
            : await measureRaw(h, p[kind], s.size, nonce, s.frames);
        const key = `${p.id}/${kind}`;
        results.set(key, [...(results.get(key) ?? []), m]);
        if (round === 0) {
          images.set(key, m.image);
          s.image?.(`${p.id}.${sizeName(s.size)}.${kind}`, m.image);
        }
      }
      const line = REFERENCE_KINDS.map((kind) => {
        const m = results.get(`${p.id}/${kind}`)!.at(-1)!;
        return `${kind} ${m.ms.toFixed(1)} ms (compile + first ${m.compileMs.toFixed(0)} ms)`;
      });
      s.log(`reference round ${round + 1}/${s.rounds} ${p.id}: ${line.join(', ')}`);
    }
  }
  const rows: ReferenceRow[] = [];
  for (const p of sources) {
    const reference = images.get(`${p.id}/reference`)!;
    for (const kind of REFERENCE_KINDS) {
      const ms = results.get(`${p.id}/${kind}`)!;
      rows.push({
        preset: p.id,
        kind,
        size: sizeName(s.size),
        msPerFrame: Math.min(...ms.map((m) => m.ms)),
        roundMs: ms.map((m) => m.ms),
        compileMs: median(ms.map((m) => m.compileMs)),
        roundCompileMs: ms.map((m) => m.compileMs),
        meanAbsError: meanAbsError(images.get(`${p.id}/${kind}`)!, reference),
      });
    }
  }
  return rows;
}
