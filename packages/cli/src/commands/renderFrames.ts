import { existsSync, mkdirSync, rmdirSync, statSync, unlinkSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { MAX_FPS, MAX_FRAMES, videoSizeProblem, type FrameRange } from '@sdfgraph/renderer/video';
import type { RenderRequest } from '@sdfgraph/renderer/settings';
import { guarded } from '../guard.js';
import { UserError } from '../io.js';
import type { VideoPageRequest } from '../video/protocol.js';

/** Where `render --frames` writes: one video file, or a folder of numbered PNGs. */
export type FramesOutput = { kind: 'webm' | 'mp4'; path: string } | { kind: 'png'; dir: string };

/** The frame rate when --fps is not given. */
export const DEFAULT_FPS = 24;

/**
 * `--frames START:END` at `--fps N`: frame numbers START up to END, END excluded (0:48 at 24 fps is
 * 2 s); frame f shows time f / N. Throws a UserError naming the flag otherwise.
 */
export function parseFrames(frames: string, fps: string | undefined): FrameRange & { first: number } {
  const m = /^(\d+):(\d+)$/.exec(frames.trim());
  const first = m ? Number(m[1]) : NaN;
  const end = m ? Number(m[2]) : NaN;
  if (!(end > first))
    throw new UserError(
      `--frames must be START:END, whole frame numbers with START < END (END excluded), e.g. 0:48 (got "${frames}")`,
    );
  if (end - first > MAX_FRAMES)
    throw new UserError(`--frames ${frames} is ${end - first} frames; at most ${MAX_FRAMES}`);
  const rate = fps === undefined ? DEFAULT_FPS : Number(fps);
  if (!Number.isInteger(rate) || rate < 1 || rate > MAX_FPS)
    throw new UserError(`--fps must be a whole number of frames per second in 1..${MAX_FPS} (got "${fps}")`);
  return { first, start: first / rate, fps: rate, count: end - first };
}

/** What -o names with --frames: OUT.webm, OUT.mp4, or a folder (ends in / or exists) for PNGs. */
export function parseFramesOutput(output: string): FramesOutput {
  const ext = /\.(webm|mp4)$/i.exec(output)?.[1]?.toLowerCase() as 'webm' | 'mp4' | undefined;
  if (ext) {
    const parent = dirname(output);
    if (!existsSync(parent) || !statSync(parent).isDirectory())
      throw new UserError(`cannot write ${output}: the folder ${parent} does not exist`);
    return { kind: ext, path: output };
  }
  if (output.endsWith('/') || (existsSync(output) && statSync(output).isDirectory()))
    return { kind: 'png', dir: output };
  throw new UserError(
    `with --frames, -o must be OUT.webm, OUT.mp4 or a folder ending in / for PNG frames (got "${output}")`,
  );
}

/** frame-0000.png style names, padded to the widest frame number. */
function frameName(n: number, last: number): string {
  return `frame-${String(n).padStart(Math.max(4, String(last).length), '0')}.png`;
}

/**
 * `sdfgraph render FILE --frames START:END --fps N -o OUT.webm|OUT.mp4|DIR/`: the animation rendered
 * in headless Chromium by the editor's export loop (renderAnimation), frame by frame at fixed times.
 * A video is written once complete; PNG frames as they come, and removed again if the render stops
 * early (error, timeout or signal), so a failed run leaves no partial output.
 */
export async function renderFramesCommand(
  req: RenderRequest,
  opts: { frames: string; fps?: string; output: string },
  timeoutS: number,
): Promise<number> {
  if (req.webgl1)
    throw new UserError('--webgl1 renders stills only; --frames renders with WebGL2 (leave out --webgl1)');
  const range = parseFrames(opts.frames, opts.fps);
  const out = parseFramesOutput(opts.output);
  const [width, height] = req.size!;
  if (out.kind !== 'png') {
    const problem = videoSizeProblem(width, height);
    if (problem) throw new UserError(`--size: ${problem}`);
  }
  const page: VideoPageRequest = {
    doc: req.doc as VideoPageRequest['doc'],
    options: req.options ?? {},
    ...(req.camera ? { camera: req.camera } : {}),
    size: [width, height],
    samples: req.samples ?? 1,
    range: { start: range.start, fps: range.fps, count: range.count },
    output: out.kind,
  };
  const written: string[] = [];
  const madeDir = out.kind === 'png' && !existsSync(out.dir);
  let complete = false;
  // process.exit (timeout, signals) runs 'exit' listeners synchronously: the PNGs go with it.
  const cleanUp = () => {
    if (complete) return;
    for (const f of written.splice(0)) rmQuietly(() => unlinkSync(f));
    if (madeDir) rmQuietly(() => rmdirSync((out as { dir: string }).dir));
  };
  process.on('exit', cleanUp);
  try {
    if (out.kind === 'png') mkdirSync(out.dir, { recursive: true });
    return await guarded('render', () => run(page, range, out, written).then(() => ((complete = true), 0)), timeoutS);
  } finally {
    cleanUp();
    process.off('exit', cleanUp);
  }
}

function rmQuietly(rm: () => void): void {
  try {
    rm();
  } catch {
    // Already gone, or not ours to remove (a folder the user had put files in).
  }
}

async function run(
  page: VideoPageRequest,
  range: FrameRange & { first: number },
  out: FramesOutput,
  written: string[],
): Promise<void> {
  const { encodePng, HarnessError } = await import('../headless.js');
  const { launchVideoRenderer } = await import('../video/run.js');
  const t0 = Date.now();
  const last = range.first + range.count - 1;
  const tty = process.stderr.isTTY;
  let video;
  try {
    video = await launchVideoRenderer({
      async sdfVideoFrame(index, width, height, rgba) {
        if (out.kind !== 'png') return;
        const file = join(out.dir, frameName(range.first + index, last));
        writeFileSync(file, encodePng({ width, height, data: new Uint8Array(Buffer.from(rgba, 'base64')) }));
        written.push(file);
      },
      sdfVideoProgress(done) {
        if (tty) process.stderr.write(`\rframe ${done}/${range.count}`);
      },
    });
  } catch (e) {
    throw new UserError((e as Error).message);
  }
  try {
    const reply = await video.render(page);
    if (tty) process.stderr.write('\n');
    if (!reply.ok)
      throw new UserError(`cannot render: ${reply.stage}: ${reply.error.split('\n').slice(0, 8).join('\n')}`);
    const seconds = (range.count / range.fps).toFixed(3);
    const what = `${range.count} frames ${range.first}..${last} at ${range.fps} fps (${seconds} s)`;
    const how = `${page.size[0]}x${page.size[1]}, ${page.samples} sample${page.samples === 1 ? '' : 's'}, ${Date.now() - t0} ms`;
    if (out.kind === 'png') {
      process.stdout.write(
        `wrote ${what} to ${out.dir} (${frameName(range.first, last)}..${frameName(last, last)}, ${how})\n`,
      );
      return;
    }
    try {
      writeFileSync(out.path, Buffer.from(reply.bytes!, 'base64'));
    } catch (e) {
      throw new UserError(`cannot write ${out.path}: ${(e as Error).message}`);
    }
    process.stdout.write(`wrote ${out.path} (${what}, ${reply.codec}, ${how})\n`);
  } catch (e) {
    if (e instanceof HarnessError) throw new UserError(e.message);
    throw e;
  } finally {
    await video.close();
  }
}
