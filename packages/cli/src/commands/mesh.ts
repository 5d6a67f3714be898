import { closeSync, openSync, renameSync, rmSync, writeSync } from 'node:fs';
import { basename, dirname, extname, join } from 'node:path';
import type { Command } from 'commander';
import { animationFrame, type SceneDocument } from '@sdfgraph/graph';
import {
  checkBounds,
  checkResolution,
  DEFAULT_RESOLUTION,
  MESH_FORMATS,
  meshDocument,
  MeshError,
  writeMesh,
  type Box,
  type MeshFormat,
  type MeshOptions,
  type MeshStats,
} from '@sdfgraph/mesh';
import { guarded } from '../guard.js';
import { defaultThreads, threadedSampler } from './meshThreads.js';
import { readScene, UserError } from '../io.js';

/** Options of `sdfgraph mesh`, as commander passes them. */
export interface MeshCommandOptions {
  output?: string;
  resolution?: string;
  bounds?: string;
  time?: string;
  /** commander's --no-colors. */
  colors?: boolean;
  method?: string;
  gpu?: boolean;
  threads?: string;
}

const METHODS: Record<string, NonNullable<MeshOptions['method']>> = {
  dc: 'dual-contouring',
  mc: 'marching-cubes',
  'dual-contouring': 'dual-contouring',
  'marching-cubes': 'marching-cubes',
};

/** Registers `sdfgraph mesh`; `done` receives the exit code. */
export function registerMesh(program: Command, done: (code: number) => void): void {
  program
    .command('mesh')
    .argument('<file>', 'scene file')
    .option('-o, --output <file>', 'OUT.stl, OUT.obj, OUT.ply or OUT.glb (the extension picks the format)')
    .option('--resolution <cells>', `cells along the longest side of the bounds (default ${DEFAULT_RESOLUTION})`)
    .option(
      '--bounds <box>',
      'the box to mesh, X0,Y0,Z0:X1,Y1,Z1 (default: the bound of the objects, without the ground plane)',
    )
    .option('--time <seconds>', 'animation time: keyframed values and value.time nodes at this time (default 0)')
    .option('--no-colors', 'leave out vertex colours')
    .option('--method <dc|mc>', 'dual contouring (sharp edges, default) or marching cubes')
    .option(
      '--gpu',
      'sample the field on the GPU in headless Chromium, as render draws (SwiftShader where Chromium has no GPU)',
    )
    .option('--threads <n>', `threads that evaluate the field on the CPU path (default: the cores, at most 4)`)
    .description("export a closed triangle mesh of the scene's objects")
    .action(async (file: string, opts: MeshCommandOptions) => done(await meshCommand(file, opts)));
}

/** Parses "X0,Y0,Z0:X1,Y1,Z1", or throws a UserError showing the form. */
export function parseBounds(text: string): Box {
  const corners = text.split(':').map((c) => c.split(',').map((s) => (s.trim() === '' ? NaN : Number(s))));
  if (corners.length !== 2 || corners.some((c) => c.length !== 3 || c.some((n) => !Number.isFinite(n)))) {
    throw new UserError(
      `--bounds must be X0,Y0,Z0:X1,Y1,Z1 (two corners of three finite numbers), e.g. -1,0,-1:1,2,1 (got "${text}")`,
    );
  }
  return { min: corners[0] as Box['min'], max: corners[1] as Box['max'] };
}

/** Checks every flag and reads the scene; throws a UserError naming the first problem. */
function meshRequest(
  file: string,
  opts: MeshCommandOptions,
): { doc: SceneDocument; output: string; format: MeshFormat; options: MeshOptions; threads: number } {
  if (!opts.output) throw new UserError('mesh needs -o OUT.stl (or .obj, .ply, .glb)');
  const format = extname(opts.output).slice(1).toLowerCase() as MeshFormat;
  if (!MESH_FORMATS.includes(format))
    throw new UserError(
      `-o ${opts.output}: the extension must be one of ${MESH_FORMATS.map((f) => `.${f}`).join(', ')}; it picks the format`,
    );
  const options: MeshOptions = { colors: opts.colors !== false };
  try {
    if (opts.resolution !== undefined)
      options.resolution = checkResolution(opts.resolution.trim() === '' ? NaN : Number(opts.resolution));
    if (opts.bounds !== undefined) options.bounds = checkBounds(parseBounds(opts.bounds));
  } catch (e) {
    if (e instanceof MeshError) throw new UserError(`--${e.code}: ${e.message}`);
    throw e;
  }
  if (opts.time !== undefined) {
    const time = Number(opts.time);
    if (opts.time.trim() === '' || !Number.isFinite(time))
      throw new UserError(`--time must be a finite number of seconds (got "${opts.time}")`);
    options.time = time;
  }
  if (opts.method !== undefined) {
    options.method = METHODS[opts.method];
    if (!options.method)
      throw new UserError(`--method must be dc (dual contouring) or mc (marching cubes) (got "${opts.method}")`);
  }
  const threads = opts.threads === undefined ? defaultThreads() : Number(opts.threads);
  if (!Number.isInteger(threads) || threads < 1 || threads > 64)
    throw new UserError(`--threads must be a whole number from 1 to 64 (got "${opts.threads}")`);
  // The scene as its keyframes have it at --time; Time nodes read the animation's (looped) time.
  const frame = animationFrame(readScene(file), options.time ?? 0);
  if (frame.doc.animation) options.time = frame.time;
  return { doc: frame.doc, output: opts.output, format, options, threads };
}

/**
 * `sdfgraph mesh FILE -o OUT.stl|.obj|.ply|.glb`: meshes the scene's objects and writes the file
 * through a temporary file beside it, renamed into place only when complete, so a refusal, an
 * error or a signal never leaves a partial file (nor replaces an existing one).
 */
export async function meshCommand(file: string, opts: MeshCommandOptions): Promise<number> {
  const req = meshRequest(file, opts);
  const temp = join(dirname(req.output), `.${basename(req.output)}.${process.pid}.tmp`);
  const cleanUp = () => rmSync(temp, { force: true });
  // guarded() ends the process on a signal: the temporary file goes with it.
  process.on('exit', cleanUp);
  try {
    return await guarded('mesh', async () => {
      const { bytes, stats } = opts.gpu ? await meshOnGpu(file, req) : await meshOnCpu(file, req);
      writeAll(temp, bytes, req.output);
      process.stdout.write(
        [
          `wrote ${req.output} (${req.format.toUpperCase()}, ${bytes.byteLength} bytes)`,
          `triangles: ${stats.triangles}`,
          `vertices: ${stats.vertices}`,
          `closed: ${stats.closed ? 'yes' : 'no'}`,
          `time: ${stats.seconds.toFixed(2)} s`,
          `resolution: ${req.options.resolution ?? DEFAULT_RESOLUTION} cells along the longest side of ` +
            `${stats.bounds.min.map(fmt).join(',')}:${stats.bounds.max.map(fmt).join(',')}`,
        ].join('\n') + '\n',
      );
      return 0;
    });
  } finally {
    cleanUp();
    process.off('exit', cleanUp);
  }
}

type Request = ReturnType<typeof meshRequest>;

async function meshOnCpu(file: string, req: Request): Promise<{ bytes: Uint8Array; stats: MeshStats }> {
  const progress = process.stderr.isTTY
    ? (f: number) => process.stderr.write(`\rmeshing ${Math.round(f * 100)} %`)
    : undefined;
  // Below resolution 64 a mesh takes well under a second: starting workers would cost more than it saves.
  const threaded =
    (req.options.resolution ?? DEFAULT_RESOLUTION) >= 64 || req.threads !== defaultThreads()
      ? threadedSampler(req.doc, req.options.time ?? 0, req.threads)
      : null;
  try {
    const options = { ...req.options, onProgress: progress, ...(threaded ? { sampler: threaded.sampler } : {}) };
    const { mesh, stats } = await meshDocument(req.doc, options);
    return { bytes: await writeMesh(mesh, req.format), stats };
  } catch (e) {
    if (e instanceof MeshError) throw new UserError(`cannot mesh ${file}: ${e.message}`);
    throw e;
  } finally {
    await threaded?.close();
    if (progress) process.stderr.write('\r\x1b[K');
  }
}

/** The same meshing with the GPU sampler, in the page of packages/cli/src/gpuMesh (loaded only for --gpu). */
async function meshOnGpu(file: string, req: Request): Promise<{ bytes: Uint8Array; stats: MeshStats }> {
  const { launchGpuMesher } = await import('../gpuMesh/run.js');
  let mesher: Awaited<ReturnType<typeof launchGpuMesher>>;
  try {
    mesher = await launchGpuMesher();
  } catch (e) {
    throw new UserError(`--gpu: ${(e as Error).message}`);
  }
  try {
    const r = await mesher.mesh({ doc: req.doc, options: req.options, sampler: 'gpu', format: req.format });
    if (!r.ok) throw new UserError(`cannot mesh ${file}: ${r.message}`);
    return { bytes: Buffer.from(r.bytes!, 'base64'), stats: r.stats };
  } finally {
    await mesher.close();
  }
}

const fmt = (x: number) => String(Number(x.toPrecision(6)));

function writeAll(temp: string, bytes: Uint8Array, output: string): void {
  try {
    const fd = openSync(temp, 'w');
    try {
      let at = 0;
      while (at < bytes.byteLength) at += writeSync(fd, bytes, at);
    } finally {
      closeSync(fd);
    }
    renameSync(temp, output);
  } catch (e) {
    throw new UserError(`cannot write ${output}: ${(e as Error).message}`);
  }
}
