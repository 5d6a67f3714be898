import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { cpus, loadavg } from 'node:os';
import { join } from 'node:path';
import { meshDocument, type MeshOptions } from '@sdfgraph/mesh';
import { getPreset } from '@sdfgraph/presets';
import { defaultThreads, threadedSampler } from '../commands/meshThreads.js';

/** The scenes and resolution of the mesh set (issue 14): a CSG scene and a fractal with flat faces. */
export const MESH_BENCH_PRESETS = ['csg-showcase', 'paper-menger'] as const;
export const MESH_BENCH_RESOLUTION = 256;

/** One timed mesh export on the CPU path (meshing only; writing a file is not timed). */
export interface MeshBenchRow {
  preset: string;
  method: NonNullable<MeshOptions['method']>;
  /** Threads evaluating the field (1: meshDocument's own CPU sampler; more: `sdfgraph mesh`'s threadedSampler). */
  threads?: number;
  resolution: number;
  /** Wall-clock seconds and the process's CPU seconds over the same span (the machine may be loaded). */
  seconds: number;
  cpuSeconds: number;
  triangles: number;
  vertices: number;
  closed: boolean;
  distances: number;
}

export interface MeshBenchResults {
  date: string;
  machine: { cpu: string; cores: number; load: number; node: string };
  rows: MeshBenchRow[];
}

/**
 * Meshes each preset at the resolution with dual contouring and marching cubes on this thread, then
 * with dual contouring on all cores (at most 4) as `sdfgraph mesh` does, one after the other.
 */
export async function runMeshBench(
  log: (line: string) => void,
  resolution = MESH_BENCH_RESOLUTION,
  presets: readonly string[] = MESH_BENCH_PRESETS,
): Promise<MeshBenchResults> {
  const rows: MeshBenchRow[] = [];
  const load = loadavg()[0];
  for (const id of presets) {
    const doc = getPreset(id)!.document;
    const runs: [NonNullable<MeshOptions['method']>, number][] = [
      ['dual-contouring', 1],
      ['marching-cubes', 1],
    ];
    if (defaultThreads() > 1) runs.push(['dual-contouring', defaultThreads()]);
    for (const [method, threads] of runs) {
      const cpu0 = process.cpuUsage();
      const t0 = performance.now();
      const threaded = threadedSampler(doc, 0, threads);
      try {
        const options = { resolution, method, ...(threaded ? { sampler: threaded.sampler } : {}) };
        const { stats } = await meshDocument(doc, options);
        const seconds = (performance.now() - t0) / 1000;
        const cpu = process.cpuUsage(cpu0);
        const row = {
          preset: id,
          method,
          threads,
          resolution,
          seconds,
          cpuSeconds: (cpu.user + cpu.system) / 1e6,
          triangles: stats.triangles,
          vertices: stats.vertices,
          closed: stats.closed,
          distances: stats.cellsSampled,
        };
        rows.push(row);
        log(
          `mesh ${id} ${method} at ${resolution}, ${threads} thread(s): ${seconds.toFixed(2)} s ` +
            `(${row.cpuSeconds.toFixed(2)} s CPU), ${row.triangles} triangles, closed ${row.closed ? 'yes' : 'no'}`,
        );
      } finally {
        await threaded?.close();
      }
    }
  }
  const c = cpus();
  return {
    date: new Date().toISOString(),
    machine: { cpu: c[0]?.model.trim() ?? 'unknown', cores: c.length, load, node: process.version },
    rows,
  };
}

const BEGIN = '<!-- mesh export: written by `sdfgraph bench --only mesh` -->';
const END = '<!-- end of mesh export -->';

/** The RESULTS.md section of a mesh run. */
export function meshMarkdown(r: MeshBenchResults): string {
  const name = (m: string) => (m === 'dual-contouring' ? 'dual contouring' : 'marching cubes');
  const lines = [
    BEGIN,
    '## Mesh export, CPU path (bench/mesh.json)',
    '',
    `\`sdfgraph bench --only mesh\` (also part of a full run), ${r.date.slice(0, 10)}: \`meshDocument\` at ` +
      `resolution ${r.rows[0]?.resolution ?? MESH_BENCH_RESOLUTION} with the CPU field (the scene's closures ` +
      `from \`createSceneField\`; 1 thread: meshDocument's own sampler, more: \`sdfgraph mesh\`'s worker ` +
      `threads, which evaluate the field while the mesher itself stays on one), ${r.machine.cpu}, ` +
      `${r.machine.cores} cores, load average ${r.machine.load.toFixed(1)} at the start, Node ${r.machine.node}. ` +
      `Wall time and the process's CPU time (all threads) over the same span; writing the file is not included.`,
    '',
    '| preset | method | threads | wall s | CPU s | triangles | vertices | closed | grid points sampled |',
    '|---|---|---:|---:|---:|---:|---:|---|---:|',
    ...r.rows.map(
      (x) =>
        `| ${x.preset} | ${name(x.method)} | ${x.threads ?? 1} | ${x.seconds.toFixed(2)} | ${x.cpuSeconds.toFixed(2)} | ` +
        `${x.triangles} | ${x.vertices} | ${x.closed ? 'yes' : 'no'} | ${x.distances} |`,
    ),
    '',
    `Under the issue's 5 s aim (dual contouring): ${dcVerdict(r.rows)}. Where wall time far exceeds CPU time the ` +
      `machine was busy with other work; CPU time is what one free core would take.`,
    END,
  ];
  return lines.join('\n');
}

function dcVerdict(rows: readonly MeshBenchRow[]): string {
  return rows
    .filter((x) => x.method === 'dual-contouring' && (x.threads ?? 1) === 1)
    .map(
      (x) =>
        `${x.preset} ${x.cpuSeconds < 5 ? 'yes' : 'no'} by CPU time (${x.cpuSeconds.toFixed(1)} s), ` +
        `${x.seconds < 5 ? 'yes' : 'no'} by wall time (${x.seconds.toFixed(1)} s)`,
    )
    .join('; ');
}

/** Puts the section into RESULTS.md's text, replacing an earlier one, else at the end. */
export function spliceMeshSection(markdown: string, section: string): string {
  const begin = markdown.indexOf(BEGIN);
  const end = markdown.indexOf(END);
  if (begin >= 0 && end > begin) return markdown.slice(0, begin) + section + markdown.slice(end + END.length);
  return markdown.replace(/\n*$/, '\n\n') + section + '\n';
}

/** `sdfgraph bench --only mesh`: the mesh set alone; writes mesh.json and replaces its section of RESULTS.md. */
export async function meshOnly(out: string, log: (line: string) => void, quick: boolean): Promise<number> {
  mkdirSync(out, { recursive: true });
  const results = await runMeshBench(log, quick ? 64 : MESH_BENCH_RESOLUTION);
  writeFileSync(join(out, 'mesh.json'), JSON.stringify(results, null, 1) + '\n');
  const file = join(out, 'RESULTS.md');
  const before = existsSync(file) ? readFileSync(file, 'utf8') : '# sdfgraph benchmark results\n';
  writeFileSync(file, spliceMeshSection(before, meshMarkdown(results)));
  log(`wrote ${join(out, 'mesh.json')} and the mesh section of ${file}`);
  return 0;
}
