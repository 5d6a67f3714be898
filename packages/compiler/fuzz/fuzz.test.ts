import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import { PRESETS } from '@sdfgraph/presets';
import { FAULTS } from './cases.js';
import { printSummary } from './cli.js';
import { fixtureFiles } from './fixtures.js';
import { bundleWorker, superviseFuzz, type JobResult } from './supervise.js';

/*
 * The fuzz suite in `npm test`: 200 cases of every fault class with a fixed seed, and every fixture
 * saved by `npm run fuzz` (tests/fixtures/fuzz/), each run in a supervised worker with a time limit.
 */

const here = dirname(fileURLToPath(import.meta.url));
const FIXTURES = join(here, '../../../tests/fixtures/fuzz');
const SEED = 20250611;
const CASES = 200;
const seeds = PRESETS.map((p) => ({ id: p.id, document: p.document }));
const tmp = mkdtempSync(join(tmpdir(), 'sdfgraph-fuzz-test-'));
let workerFile = '';

beforeAll(async () => {
  workerFile = await bundleWorker(join(here, 'worker.ts'), join(tmp, 'worker.mjs'));
}, 60_000);

const failures = (results: JobResult[]) =>
  results
    .filter((r) => r.report.problems.length > 0)
    .map(
      (r) =>
        `${'index' in r.job ? `case ${r.job.index}` : r.job.fixture} [${r.report.fault}] ${r.report.note}: ${r.report.problems.join(' / ')}`,
    );

describe('fuzz: hostile and broken documents', () => {
  it(`${CASES} generated cases are accepted and compile to valid GLSL, or rejected with readable diagnostics, each within 2 s`, async () => {
    const jobs = Array.from({ length: CASES }, (_, index) => ({ index }));
    const results = await superviseFuzz({
      workerFile,
      jobs,
      seeds,
      seed: SEED,
      glslangEvery: 2,
      limitMs: 2000,
      hangMs: 20_000,
    });
    printSummary(results.map((r) => r.report));
    expect(failures(results)).toEqual([]);
    expect(results).toHaveLength(CASES);
    expect(new Set(results.map((r) => r.report.fault))).toEqual(new Set(FAULTS.map((f) => f.id)));
    for (const p of PRESETS)
      expect(
        results.some((r) => r.report.note.startsWith(`preset ${p.id}:`)),
        p.id,
      ).toBe(true);
    expect(results.filter((r) => r.report.glslang).length).toBeGreaterThanOrEqual(20);
  }, 120_000);

  it('replays every saved fixture', async () => {
    const jobs = fixtureFiles(FIXTURES).map((fixture) => ({ fixture }));
    expect(jobs.length).toBeGreaterThan(0);
    const results = await superviseFuzz({
      workerFile,
      jobs,
      seeds,
      seed: 0,
      glslangEvery: 1,
      limitMs: 2000,
      hangMs: 20_000,
    });
    expect(failures(results)).toEqual([]);
    expect(results).toHaveLength(jobs.length);
  }, 120_000);

  it('reports a case that hangs or crashes its worker, then goes on with the next', async () => {
    // A stand-in worker: job 1 never finishes, job 2 kills the thread, the others pass.
    const fake = join(tmp, 'fake.mjs');
    writeFileSync(
      fake,
      `import { parentPort, workerData } from 'node:worker_threads';
      workerData.jobs.forEach((job, i) => {
        parentPort.postMessage({ type: 'start', job: i, fault: 'f', note: 'case ' + job.index });
        if (job.index === 1) for (;;);
        if (job.index === 2) throw new Error('boom');
        parentPort.postMessage({ type: 'done', job: i, report: { fault: 'f', note: '', accepted: true, ms: 1, glslang: false, problems: [] } });
      });
      parentPort.postMessage({ type: 'end' });`,
    );
    const jobs = [0, 1, 2, 3].map((index) => ({ index }));
    const results = await superviseFuzz({
      workerFile: fake,
      jobs,
      seeds: [],
      seed: 0,
      glslangEvery: 0,
      limitMs: 2000,
      hangMs: 500,
    });
    expect(results.map((r) => [r.job, r.report.problems[0]?.replace(/:.*/, '')])).toEqual([
      [{ index: 0 }, undefined],
      [{ index: 1 }, 'hang'],
      [{ index: 2 }, 'the worker crashed'],
      [{ index: 3 }, undefined],
    ]);
  }, 30_000);
});
