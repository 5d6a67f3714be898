import { writeFileSync } from 'node:fs';
import type { Command } from 'commander';
import { animationFrame, type SceneDocument } from '@sdfgraph/graph';
import {
  MAX_SAMPLES,
  RENDER_MODES,
  RENDER_OPTION_TABLE,
  type OptionDescription,
  type RenderMode,
  type RenderOptions,
  type RenderRequest,
} from '@sdfgraph/renderer/settings';
import { guarded, MAX_TIMEOUT_S } from '../guard.js';
import { readScene, UserError } from '../io.js';

/** Options of `sdfgraph render`, as commander passes them. */
export interface RenderCommandOptions {
  output?: string;
  size?: string;
  mode?: string;
  camera?: string;
  time?: string;
  samples?: string;
  set?: string[];
  webgl1?: boolean;
  timeout?: string;
  /** `START:END`: render an animation's frames (see renderFrames.ts). */
  frames?: string;
  fps?: string;
}

/** How long a render may take unless --timeout says otherwise. */
export const DEFAULT_TIMEOUT_S = 120;

const MAX_SIDE = 4096;

function parseSize(s: string): [number, number] {
  const m = /^(\d+)x(\d+)$/.exec(s.trim());
  const w = m ? Number(m[1]) : NaN;
  const h = m ? Number(m[2]) : NaN;
  if (!(w >= 1 && h >= 1 && w <= MAX_SIDE && h <= MAX_SIDE))
    throw new UserError(`--size must be WIDTHxHEIGHT with sides 1..${MAX_SIDE}, e.g. 500x400 (got "${s}")`);
  return [w, h];
}

function parseCamera(s: string): RenderRequest['camera'] {
  const parts = s.split(':');
  const nums = parts.map((p) => p.split(',').map(Number));
  if (parts.length !== 2 || nums.some((v) => v.length !== 3 || v.some((n) => !Number.isFinite(n)))) {
    throw new UserError(`--camera must be EX,EY,EZ:TX,TY,TZ (eye and target), e.g. 0,2,6:0,0.5,0 (got "${s}")`);
  }
  return { eye: nums[0] as [number, number, number], target: nums[1] as [number, number, number] };
}

function parseNumber(name: string, s: string, lo: number, hi: number, int = false): number {
  const n = Number(s);
  if (!Number.isFinite(n) || n < lo || n > hi || (int && !Number.isInteger(n)))
    throw new UserError(`--${name} must be ${int ? 'an integer' : 'a number'} in ${lo}..${hi} (got "${s}")`);
  return n;
}

/** `--set key=value`: any renderer option (see RENDER_OPTION_TABLE), values as JSON or plain words. */
function parseSet(items: string[]): Partial<RenderOptions> {
  const out: Record<string, unknown> = {};
  for (const item of items) {
    const eq = item.indexOf('=');
    const key = eq > 0 ? item.slice(0, eq) : '';
    const spec = RENDER_OPTION_TABLE.find((d) => d.key === key);
    if (!spec)
      throw new UserError(
        `--set ${item}: unknown option "${key}"; options: ${RENDER_OPTION_TABLE.map((d) => d.key).join(', ')}`,
      );
    const raw = item.slice(eq + 1);
    let value: unknown = raw;
    if (spec.type !== 'enum') {
      try {
        value = JSON.parse(raw.includes(',') && !raw.startsWith('[') ? `[${raw}]` : raw);
      } catch {
        throw new UserError(`--set ${item}: "${raw}" is not a ${spec.type} value`);
      }
    }
    const problem = optionProblem(spec, value);
    if (problem) throw new UserError(`--set ${item}: ${key} ${problem}`);
    out[key] = value;
  }
  return out as Partial<RenderOptions>;
}

/** What is wrong with a --set value, or null: the renderer would silently clamp or ignore it. */
function optionProblem(spec: OptionDescription, value: unknown): string | null {
  switch (spec.type) {
    case 'bool':
      return typeof value === 'boolean' ? null : 'must be true or false';
    case 'enum':
      return spec.options.includes(value as string) ? null : `must be one of ${spec.options.join(', ')}`;
    case 'vec3':
    case 'color': {
      const ok =
        Array.isArray(value) &&
        value.length === 3 &&
        value.every((c) => typeof c === 'number' && Number.isFinite(c) && (spec.type === 'vec3' || (c >= 0 && c <= 1)));
      return ok
        ? null
        : `must be three ${spec.type === 'color' ? 'numbers in 0..1' : 'finite numbers'}, e.g. ${spec.key}=${(spec.default as number[]).join(',')}`;
    }
    default: {
      const n = value as number;
      if (spec.choices) return spec.choices.includes(n) ? null : `must be one of ${spec.choices.join(', ')}`;
      const ok =
        typeof n === 'number' && n >= spec.min && n <= spec.max && (spec.type === 'float' || Number.isInteger(n));
      return ok ? null : `must be ${spec.type === 'int' ? 'an integer' : 'a number'} in ${spec.min}..${spec.max}`;
    }
  }
}

/**
 * `sdfgraph render FILE -o OUT.png`: renders a scene in headless Chromium with the real renderer,
 * stopping past --timeout seconds (default DEFAULT_TIMEOUT_S) or on a signal (see guarded).
 */
export async function renderCommand(file: string, opts: RenderCommandOptions): Promise<number> {
  const timeoutS =
    opts.timeout === undefined ? DEFAULT_TIMEOUT_S : parseNumber('timeout', opts.timeout, 1, MAX_TIMEOUT_S);
  const req = renderRequest(file, opts);
  if (opts.frames !== undefined || opts.fps !== undefined) {
    if (opts.frames === undefined) throw new UserError('--fps needs --frames START:END');
    if (opts.time !== undefined && opts.time !== '0')
      throw new UserError('--time renders one still; --frames renders each frame at its own time: use one of them');
    const { renderFramesCommand } = await import('./renderFrames.js');
    return renderFramesCommand(req, { frames: opts.frames, fps: opts.fps, output: opts.output! }, timeoutS);
  }
  if (/\.(webm|mp4)$/i.test(opts.output!))
    throw new UserError(`-o ${opts.output} is a video: add --frames START:END (and --fps N) to render an animation`);
  // The still shows the scene as its keyframes have it at --time (Time nodes at the animation's looped time).
  const still = { ...req, ...animationFrame(req.doc, req.time) };
  return guarded(
    'render',
    () => renderToFile(file, opts.output!, still, performance.now() + timeoutS * 1000),
    timeoutS,
  );
}

/** Checks every flag and reads the scene before a browser starts. */
function renderRequest(file: string, opts: RenderCommandOptions): RenderRequest & { doc: SceneDocument; time: number } {
  if (!opts.output) throw new UserError('render needs -o OUT.png (or, with --frames, OUT.webm, OUT.mp4 or DIR/)');
  const doc = readScene(file);
  const options: Partial<RenderOptions> = parseSet(opts.set ?? []);
  if (opts.mode !== undefined) {
    if (!RENDER_MODES.includes(opts.mode as RenderMode))
      throw new UserError(`--mode must be one of ${RENDER_MODES.join(', ')} (got "${opts.mode}")`);
    options.mode = opts.mode as RenderMode;
  }
  const req: RenderRequest & { doc: SceneDocument; time: number } = {
    doc,
    options,
    size: parseSize(opts.size ?? '500x400'),
    time: opts.time === undefined ? 0 : parseNumber('time', opts.time, -1e6, 1e6),
    samples: opts.samples === undefined ? 1 : parseNumber('samples', opts.samples, 1, MAX_SAMPLES, true),
    webgl1: !!opts.webgl1,
  };
  if (opts.camera !== undefined) req.camera = parseCamera(opts.camera);
  return req;
}

async function renderToFile(file: string, output: string, req: RenderRequest, deadline: number): Promise<number> {
  // The browser side (playwright-core, pngjs) loads only here, so that the light commands start quickly.
  const { encodePng, HarnessError, launchHarness } = await import('../headless.js');
  const t0 = Date.now();
  let harness;
  try {
    harness = await launchHarness();
  } catch (e) {
    throw new UserError((e as Error).message);
  }
  try {
    const img = await harness.render({ ...req, timeLimitMs: Math.max(1, deadline - performance.now()) });
    try {
      writeFileSync(output, encodePng(img));
    } catch (e) {
      throw new UserError(`cannot write ${output}: ${(e as Error).message}`);
    }
    process.stdout.write(
      `wrote ${output} (${img.width}x${img.height}, ${img.api}, ${req.samples} sample${req.samples === 1 ? '' : 's'}, ${Date.now() - t0} ms)\n`,
    );
    return 0;
  } catch (e) {
    if (e instanceof HarnessError) {
      const where = e.response?.problems
        .filter((p) => p.nodeId || p.line)
        .map((p) => `  ${p.nodeId ? `node ${p.nodeId}` : `line ${p.line}`}: ${p.message}`)
        .join('\n');
      const hint =
        e.response?.stage === 'time'
          ? '\n  lower --size or --samples, lighten the scene (--set maxSteps=..., aaSamples=1, reflectionBounces=0, shadows=false), or raise --timeout'
          : '';
      throw new UserError(`cannot render ${file}: ${e.message.split('\n')[0]}${where ? `\n${where}` : ''}${hint}`);
    }
    throw e;
  } finally {
    await harness.close();
  }
}

/** Registers `render` on the CLI (called from main.ts). */
export function registerRender(program: Command, setCode: (code: number) => void): void {
  program
    .command('render')
    .argument('<file>', 'scene file (.sdfgraph.json)')
    .option('-o, --output <file>', 'PNG to write')
    .option('--size <WxH>', 'image size in pixels', '500x400')
    .option('--mode <mode>', `render mode: ${RENDER_MODES.join(' | ')}`)
    .option('--camera <eye:target>', 'camera as EX,EY,EZ:TX,TY,TZ')
    .option('--time <seconds>', 'animation time', '0')
    .option('--samples <n>', `progressive frames to accumulate (anti-aliasing, depth of field), 1..${MAX_SAMPLES}`, '1')
    .option('--set <key=value...>', 'any renderer option, e.g. --set fogDensity=0.1 aaSamples=4')
    .option('--webgl1', 'render with the WebGL1 path')
    .option(
      '--frames <start:end>',
      'render frames START up to END (excluded) of the animation, to -o OUT.webm, OUT.mp4 or DIR/',
    )
    .option('--fps <n>', 'frames per second with --frames (frame f shows time f / fps)')
    .option('--timeout <seconds>', `stop with exit 1 after this long (1..${MAX_TIMEOUT_S})`, String(DEFAULT_TIMEOUT_S))
    .description('render a scene to a PNG in headless Chromium')
    .action(async (file: string, opts: RenderCommandOptions) => {
      setCode(await renderCommand(file, opts));
    });
}
