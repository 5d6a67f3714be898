import { join } from 'node:path';
import { FAULTS, fuzzCase, type SeedDocument } from './cases.js';
import { fixtureFiles, saveFixture } from './fixtures.js';
import type { CaseReport } from './oracle.js';
import { superviseFuzz, type JobResult } from './supervise.js';
import type { FuzzJob } from './worker.js';

/** Options of `npm run fuzz`. */
export interface FuzzCliOptions {
  cases: number;
  seed: number;
  /** First case index (to resume or re-run part of a run). */
  from: number;
  glslangEvery: number;
  limitMs: number;
  hangMs: number;
  /** Save failing cases under tests/fixtures/fuzz/. */
  save: boolean;
  /** Also replay the saved fixtures. */
  replay: boolean;
}

const USAGE = `usage: npm run fuzz -- [--cases N] [--seed S] [--from I] [--glslang-every K] [--limit-ms MS] [--hang-ms MS] [--no-save] [--no-replay]`;

/** Parses `--cases 5000 --seed 7 ...`; unknown flags are an error. */
export function parseFuzzArgs(argv: readonly string[]): FuzzCliOptions {
  const o: FuzzCliOptions = {
    cases: 5000,
    seed: Date.now() % 2147483647,
    from: 0,
    glslangEvery: 10,
    limitMs: 2000,
    hangMs: 20000,
    save: true,
    replay: true,
  };
  const numeric: Record<string, keyof FuzzCliOptions> = {
    '--cases': 'cases',
    '--seed': 'seed',
    '--from': 'from',
    '--glslang-every': 'glslangEvery',
    '--limit-ms': 'limitMs',
    '--hang-ms': 'hangMs',
  };
  for (let i = 0; i < argv.length; i++) {
    const flag = argv[i];
    if (flag === '--no-save') o.save = false;
    else if (flag === '--no-replay') o.replay = false;
    else if (flag in numeric && /^\d+$/.test(argv[i + 1] ?? '')) (o[numeric[flag]] as number) = Number(argv[++i]);
    else throw new Error(`${flag}: unknown option or missing number\n${USAGE}`);
  }
  return o;
}

/**
 * `npm run fuzz`: runs thousands of cases in a supervised worker, prints a summary per fault class,
 * and saves each failing case as a fixture that the vitest fuzz suite replays. Returns the exit code.
 */
export async function runFuzzCli(
  argv: readonly string[],
  env: { root: string; workerFile: string; seeds: SeedDocument[] },
): Promise<number> {
  const o = parseFuzzArgs(argv);
  const dir = join(env.root, 'tests/fixtures/fuzz');
  const fixtures = o.replay ? fixtureFiles(dir) : [];
  const jobs: FuzzJob[] = [
    ...fixtures.map((fixture) => ({ fixture })),
    ...Array.from({ length: o.cases }, (_, i) => ({ index: o.from + i })),
  ];
  console.log(
    `fuzz: seed ${o.seed}, cases ${o.from}..${o.from + o.cases - 1}, ${fixtures.length} saved fixtures, ${FAULTS.length} fault classes`,
  );
  const started = Date.now();
  let done = 0;
  const results: JobResult[] = await superviseFuzz({
    workerFile: env.workerFile,
    jobs,
    seeds: env.seeds,
    seed: o.seed,
    glslangEvery: o.glslangEvery,
    limitMs: o.limitMs,
    hangMs: o.hangMs,
    onReport: (job, r) => {
      if (r.problems.length > 0)
        console.log(
          `FAIL ${'index' in job ? `case ${job.index}` : job.fixture} [${r.fault}] ${r.note.slice(0, 160)}\n  ${r.problems.slice(0, 5).join('\n  ')}`,
        );
      if (++done % 500 === 0) console.log(`  ${done}/${jobs.length} in ${Math.round((Date.now() - started) / 1000)} s`);
    },
  });
  printSummary(results.map((r) => r.report));
  const failed = results.filter((r) => r.report.problems.length > 0);
  if (o.save) {
    for (const { job, report } of failed) {
      if (!('index' in job)) continue;
      const file = saveFixture(dir, `${report.fault}-${o.seed}-${job.index}`, fuzzCase(o.seed, job.index, env.seeds), {
        seed: o.seed,
        index: job.index,
        problems: report.problems,
      });
      console.log(`saved ${file}`);
    }
  }
  console.log(
    `${results.length} cases in ${Math.round((Date.now() - started) / 1000)} s: ${failed.length} failed (seed ${o.seed})`,
  );
  return failed.length > 0 ? 1 : 0;
}

/** One line per fault class: cases, accepted, glslang-checked, failed, slowest call. */
export function printSummary(reports: readonly CaseReport[]): void {
  const rows = new Map<string, { n: number; accepted: number; glslang: number; failed: number; maxMs: number }>();
  for (const r of reports) {
    const row = rows.get(r.fault) ?? { n: 0, accepted: 0, glslang: 0, failed: 0, maxMs: 0 };
    row.n++;
    row.accepted += r.accepted ? 1 : 0;
    row.glslang += r.glslang ? 1 : 0;
    row.failed += r.problems.length > 0 ? 1 : 0;
    row.maxMs = Math.max(row.maxMs, r.ms);
    rows.set(r.fault, row);
  }
  console.log('class                  cases accepted glslang failed  slowest');
  for (const [fault, r] of [...rows].sort()) {
    console.log(
      `${fault.padEnd(22)} ${String(r.n).padStart(5)} ${String(r.accepted).padStart(8)} ` +
        `${String(r.glslang).padStart(7)} ${String(r.failed).padStart(6)} ` +
        `${String(Math.round(r.maxMs)).padStart(6)} ms`,
    );
  }
}
