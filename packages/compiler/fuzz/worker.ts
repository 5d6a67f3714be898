import { parentPort, workerData } from 'node:worker_threads';
import { compileGraph } from '@sdfgraph/compiler';
import { fuzzCase, type FuzzCase, type SeedDocument } from './cases.js';
import { fixtureCase, readFixture } from './fixtures.js';
import { runCase, type CaseReport } from './oracle.js';

/*
 * The fuzz worker (bundled with esbuild and run in a worker thread by superviseFuzz): runs its jobs in
 * order and reports each one's start before running it, so the supervisor knows which case hung.
 */

/** A generated case (by index) or a saved fixture file. */
export type FuzzJob = { index: number } | { fixture: string };

/** The worker's `workerData`. */
export interface WorkerInput {
  seed: number;
  jobs: FuzzJob[];
  seeds: SeedDocument[];
  /** Check the shader of every n-th accepted case with glslangValidator (0: never). */
  glslangEvery: number;
  limitMs: number;
}

/** What the worker posts: each job's start (before it runs) and result, then the end. */
export type WorkerMessage =
  | { type: 'start'; job: number; fault: string; note: string }
  | { type: 'done'; job: number; report: CaseReport }
  | { type: 'end' };

/** The case a job stands for. */
export function jobCase(job: FuzzJob, seed: number, seeds: readonly SeedDocument[]): FuzzCase {
  return 'fixture' in job ? fixtureCase(readFixture(job.fixture)) : fuzzCase(seed, job.index, seeds);
}

function main(port: NonNullable<typeof parentPort>, input: WorkerInput): void {
  // Warm the compiler up first, so the first case's time is not the JIT's.
  for (const s of input.seeds) compileGraph(s.document, { target: 'webgl2' });
  let untilGlslang = 0;
  input.jobs.forEach((job, i) => {
    let c: FuzzCase;
    try {
      c = jobCase(job, input.seed, input.seeds);
    } catch (e) {
      const report = {
        fault: 'generator',
        note: String(job),
        accepted: false,
        ms: 0,
        glslang: false,
        problems: [`the case could not be made: ${(e as Error).stack}`],
      };
      port.postMessage({ type: 'done', job: i, report } satisfies WorkerMessage);
      return;
    }
    port.postMessage({ type: 'start', job: i, fault: c.fault, note: c.note } satisfies WorkerMessage);
    const glslang = input.glslangEvery > 0 && untilGlslang <= 0;
    const report = runCase(c, { glslang, bake: ('index' in job ? job.index : i) % 2 === 1, limitMs: input.limitMs });
    if (report.glslang) untilGlslang = input.glslangEvery - 1;
    else if (report.accepted) untilGlslang--;
    port.postMessage({ type: 'done', job: i, report } satisfies WorkerMessage);
  });
  port.postMessage({ type: 'end' } satisfies WorkerMessage);
}

if (parentPort && workerData?.jobs) main(parentPort, workerData as WorkerInput);
