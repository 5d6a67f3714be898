import { Worker } from 'node:worker_threads';
import type { SeedDocument } from './cases.js';
import type { CaseReport } from './oracle.js';
import type { FuzzJob, WorkerInput, WorkerMessage } from './worker.js';

/** What superviseFuzz runs, and how it guards the worker. */
export interface SuperviseOptions extends Omit<WorkerInput, 'jobs'> {
  /** The bundled worker (see bundleWorker). */
  workerFile: string;
  jobs: FuzzJob[];
  seeds: SeedDocument[];
  /** A case with no result after this long is a hang: the worker is stopped and a new one goes on. */
  hangMs: number;
  /** Heap limit of the worker; a case that needs more is reported as a crash. */
  memoryMb?: number;
  onReport?: (job: FuzzJob, report: CaseReport) => void;
}

/** One job and its report. */
export interface JobResult {
  job: FuzzJob;
  report: CaseReport;
}

/**
 * Runs fuzz jobs in a worker thread with a watchdog. A case that hangs or crashes the worker (stack,
 * heap) is reported as a failure of that case, and a fresh worker carries on with the next one, so a
 * real hang is caught instead of freezing the run.
 */
export function superviseFuzz(options: SuperviseOptions): Promise<JobResult[]> {
  const { workerFile, jobs, hangMs, memoryMb = 2048, onReport, ...input } = options;
  const results: JobResult[] = [];
  const record = (at: number, report: CaseReport) => {
    results.push({ job: jobs[at], report });
    onReport?.(jobs[at], report);
  };
  return new Promise((resolve) => {
    let next = 0;
    const startWorker = () => {
      if (next >= jobs.length) return resolve(results);
      const from = next;
      const workerInput: WorkerInput = { ...input, jobs: jobs.slice(from) };
      const worker = new Worker(workerFile, {
        workerData: workerInput,
        resourceLimits: { maxOldGenerationSizeMb: memoryMb },
      });
      let current: { at: number; fault: string; note: string } | null = null;
      let timer: ReturnType<typeof setTimeout> | undefined;
      let over = false;
      const fail = (why: string) => {
        if (over) return;
        over = true;
        clearTimeout(timer);
        const at = current?.at ?? next;
        record(at, {
          fault: current?.fault ?? 'unknown',
          note: current?.note ?? '',
          accepted: false,
          ms: 0,
          glslang: false,
          problems: [why],
        });
        next = at + 1;
        void worker.terminate().then(startWorker);
      };
      worker.on('message', (msg: WorkerMessage) => {
        if (over) return;
        if (msg.type === 'start') {
          current = { at: from + msg.job, fault: msg.fault, note: msg.note };
          timer = setTimeout(() => fail(`hang: no result after ${hangMs} ms`), hangMs);
        } else if (msg.type === 'done') {
          clearTimeout(timer);
          current = null;
          record(from + msg.job, msg.report);
          next = from + msg.job + 1;
        } else {
          over = true;
          void worker.terminate().then(() => resolve(results));
        }
      });
      worker.on('error', (e) => fail(`the worker crashed: ${e.message}`));
      worker.on('exit', (code) => fail(`the worker exited with code ${code}`));
    };
    startWorker();
  });
}

/** Bundles the worker (TypeScript sources, `source` export condition) into `outfile` with esbuild. */
export async function bundleWorker(workerTs: string, outfile: string): Promise<string> {
  const { build } = await import('esbuild');
  await build({
    entryPoints: [workerTs],
    outfile,
    bundle: true,
    platform: 'node',
    format: 'esm',
    target: 'node20',
    conditions: ['source'],
    logLevel: 'warning',
  });
  return outfile;
}
