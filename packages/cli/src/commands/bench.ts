import type { Command } from 'commander';
import { guarded } from '../guard.js';

/** Options of `sdfgraph bench`, as commander passes them. */
export interface BenchCommandOptions {
  quick?: boolean;
  sizes?: string;
  qualitySizes?: string;
  presets?: string;
  scaling?: string;
  frames?: string;
  out?: string;
  images?: boolean;
  exportGpu?: string | boolean;
  cullStyles?: string | boolean;
  counts?: boolean;
  resume?: boolean;
  only?: string;
  rounds?: string;
}

/** Registers `bench` on the CLI (called from main.ts). */
export function registerBench(program: Command, setCode: (code: number) => void): void {
  program
    .command('bench')
    .option('--quick', 'small size, two scaling scenes, few frames; writes to bench/out/quick')
    .option('--sizes <WxH,...>', 'render sizes (default 500x400,1920x1080)')
    .option('--quality-sizes <WxH,...>', 'sizes at which holes and error are measured (default: the first size)')
    .option('--presets <id,...>', 'only these presets')
    .option('--scaling <n,...>', 'primitive counts of the scaling scenes (default 16,64,256; none to skip)')
    .option('--frames <n>', 'frames timed at 500x400 (fewer at larger sizes)')
    .option('--out <dir>', 'where results.json and RESULTS.md go (default bench/)')
    .option('--images', 'also write every compared image as PNG under bench/out/images')
    .option('--resume', 'keep the presets an interrupted run with the same settings already measured')
    .option(
      '--export-gpu [dir]',
      'only write the per-preset shader and uniform files for bench/gpu (default bench/gpu/scenes)',
    )
    .option(
      '--cull-styles [dir]',
      'only write the scaling scenes in every culling style for bench/gpu (default bench/gpu/cull)',
    )
    .option('--counts', 'with --cull-styles: also the builds that count evaluations, primitives and culling spheres')
    .option(
      '--only <section>',
      'run one section alone and replace only its part of RESULTS.md: reference (editor, shadertoy export and ' +
        'hand-written shaders), mesh (mesh export at resolution 256, CPU path)',
    )
    .option(
      '--rounds <n>',
      'interleaved rounds of the reference comparison: best frame, median compile (default 3; --quick 1)',
    )
    .description('benchmark marching: evaluations per pixel, frame and compile times, error against a reference')
    .action(async (opts: BenchCommandOptions) => {
      // The benchmark loads the browser side, the presets and the bench modules: only when it runs.
      const { benchCommand } = await import('./benchRun.js');
      setCode(await guarded('bench', () => benchCommand(opts)));
    });
}
