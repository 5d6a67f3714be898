import { spawn, spawnSync } from 'node:child_process';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { setTimeout as sleep } from 'node:timers/promises';
import { describe, expect, it } from 'vitest';

// `sdfgraph render` ends early in three ways: a signal, its --timeout, or the page's prediction
// that the render cannot fit the time left. Each ends with one line, never a stack trace, and
// leaves no Chromium behind. The built CLI and the system Chromium are run as a user runs them.
const BIN = join(__dirname, '../bin/sdfgraph.js');
const dir = mkdtempSync(join(tmpdir(), 'sdfgraph-guard-'));
const MANDELBOX = join(__dirname, '../../presets/scenes/mandelbox.sdfgraph.json');
/** The worst case: a Mandelbox with every step and sample setting at its maximum. */
const HEAVY = [
  'render',
  MANDELBOX,
  '-o',
  join(dir, 'heavy.png'),
  '--size',
  '2000x2000',
  '--samples',
  '256',
  '--set',
  'maxSteps=4096',
  'maxStepsCap=4096',
  'shadowSteps=4096',
  'aaSamples=9',
  'reflectionBounces=3',
];

/** Child processes of `pid` (Chromium, which Playwright starts detached). */
function childrenOf(pid: number): number[] {
  const r = spawnSync('ps', ['-o', 'pid=', '--ppid', String(pid)], { encoding: 'utf8' });
  return r.stdout
    .split('\n')
    .map(Number)
    .filter((n) => n > 0);
}

function alive(pid: number): boolean {
  try {
    process.kill(pid, 0);
    return true;
  } catch {
    return false;
  }
}

/** Starts a render, and once its Chromium has run for a while (rendering), sends `signal`. */
async function signalDuringRender(
  signal: NodeJS.Signals,
): Promise<{ code: number | null; stderr: string; browser: number[] }> {
  const child = spawn(process.execPath, [BIN, ...HEAVY], { stdio: ['ignore', 'pipe', 'pipe'] });
  let stderr = '';
  child.stderr.on('data', (d) => (stderr += d));
  const exited = new Promise<number | null>((resolve) => child.on('exit', (code) => resolve(code)));
  let browser: number[] = [];
  try {
    for (let i = 0; i < 600 && browser.length === 0; i++) {
      await sleep(100);
      browser = childrenOf(child.pid!);
    }
    await sleep(3000); // the harness loads and the heavy shader compiles and draws
    child.kill(signal);
    const code = await Promise.race([exited, sleep(30000, 'hung' as const)]);
    for (let i = 0; i < 50 && browser.some(alive); i++) await sleep(100);
    return { code: code === 'hung' ? null : code, stderr, browser };
  } finally {
    // A CLI that ignored the signal must not keep drawing the heaviest scene under the next test.
    for (const pid of [child.pid!, ...browser].filter(alive)) process.kill(pid, 'SIGKILL');
  }
}

describe('render stops cleanly', () => {
  it('on SIGTERM as on SIGINT: one line naming the signal, exit 128 + its number, Chromium gone', async () => {
    const term = await signalDuringRender('SIGTERM');
    expect(term.browser.length).toBeGreaterThan(0);
    expect(term.stderr).toBe('sdfgraph: render stopped by SIGTERM\n');
    expect(term.code).toBe(143);
    expect(term.browser.filter(alive)).toEqual([]);
    const int = await signalDuringRender('SIGINT');
    expect(int.stderr).toBe('sdfgraph: render stopped by SIGINT\n');
    expect(int.code).toBe(130);
    expect(int.browser.filter(alive)).toEqual([]);
  }, 120000);

  it('past --timeout, saying how long it ran and how to raise the limit', () => {
    const t0 = performance.now();
    const r = spawnSync(process.execPath, [BIN, ...HEAVY, '--timeout', '1'], { encoding: 'utf8', timeout: 60000 });
    expect(r.status).toBe(1);
    expect(r.stderr).toMatch(
      /^sdfgraph: render stopped after \d+\.\d s, its time limit \(--timeout 1\); raise the limit with --timeout SECONDS \(at most 86400\)\n$/,
    );
    expect(performance.now() - t0).toBeLessThan(30000);
  }, 70000);

  it('before drawing a full frame when probe frames predict far more than the time left', () => {
    const t0 = performance.now();
    const r = spawnSync(process.execPath, [BIN, ...HEAVY, '--timeout', '100'], { encoding: 'utf8', timeout: 120000 });
    expect(r.status).toBe(1);
    expect(r.stderr).toMatch(
      new RegExp(
        /^sdfgraph: cannot render .*mandelbox\.sdfgraph\.json: over the time limit: /.source +
          /this render would take about \d+ (min|h) \(256 frames of about .+, /.source +
          /timed on frames at 1\/\d+ of the width and height\), and \d+ s of its time limit are left\n/.source +
          / {2}lower --size or --samples, .* or raise --timeout\n$/.source,
      ),
    );
    // The limit was 100 s; the refusal comes once the shader is compiled and a few probes are drawn.
    expect(performance.now() - t0).toBeLessThan(80000);
  }, 130000);
});

describe('render flags', () => {
  const scene = MANDELBOX;
  const refused = (...args: string[]) =>
    spawnSync(process.execPath, [BIN, 'render', scene, '-o', join(dir, 'x.png'), ...args], { encoding: 'utf8' });
  it('are checked before a browser starts, each refusal naming the flag and its range', () => {
    expect(refused('--samples', '257').stderr).toBe('sdfgraph: --samples must be an integer in 1..256 (got "257")\n');
    expect(refused('--timeout', '0').stderr).toBe('sdfgraph: --timeout must be a number in 1..86400 (got "0")\n');
    expect(refused('--set', 'maxSteps=99999').stderr).toBe(
      'sdfgraph: --set maxSteps=99999: maxSteps must be an integer in 1..4096\n',
    );
    expect(refused('--set', 'aaSamples=5').stderr).toBe(
      'sdfgraph: --set aaSamples=5: aaSamples must be one of 1, 4, 9\n',
    );
    expect(refused('--set', 'mode=shiny').stderr).toBe(
      'sdfgraph: --set mode=shiny: mode must be one of color, depth, steps, normals, quality\n',
    );
    expect(refused('--set', 'shadows=2').stderr).toBe('sdfgraph: --set shadows=2: shadows must be true or false\n');
    expect(refused('--set', 'background=2,0,0').stderr).toMatch(
      /^sdfgraph: --set background=2,0,0: background must be three numbers in 0\.\.1, e\.g\. background=/,
    );
    expect(refused('--samples', '257').status).toBe(1);
  });
});
