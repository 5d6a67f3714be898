import { spawn, execFileSync, type ChildProcess } from 'node:child_process';
import { mkdirSync, mkdtempSync, rmSync, utimesSync, writeFileSync } from 'node:fs';
import { createServer } from 'node:net';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterEach, describe, expect, it } from 'vitest';
// @ts-expect-error: a plain .mjs build script, without type declarations
import { BUILD_STAMP, buildIsCurrent } from './buildState.mjs';

// Issue 19, item 8: stopping `npm start` left scripts/start.mjs and Vite running, still answering on the port.
const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const started: ChildProcess[] = [];

/** A port nothing listens on now. */
function freePort(): Promise<number> {
  return new Promise((resolve, reject) => {
    const s = createServer().listen(0, '127.0.0.1', () => {
      const { port } = s.address() as { port: number };
      s.close(() => resolve(port));
    });
    s.on('error', reject);
  });
}

const answers = (port: number) =>
  fetch(`http://127.0.0.1:${port}/`).then(
    (r) => r.status,
    () => 0,
  );

async function until(what: string, test: () => Promise<boolean>, ms: number) {
  for (const end = Date.now() + ms; Date.now() < end;) {
    if (await test()) return;
    await new Promise((r) => setTimeout(r, 200));
  }
  throw new Error(`timed out waiting for ${what}`);
}

/** Every process below `pid`, found through ps. */
function descendants(pid: number): number[] {
  const out = execFileSync('ps', ['-e', '-o', 'pid=,ppid='], { encoding: 'utf8' });
  const pairs = out
    .trim()
    .split('\n')
    .map((l) => l.trim().split(/\s+/).map(Number));
  const below = (p: number): number[] => pairs.filter(([, pp]) => pp === p).flatMap(([c]) => [c, ...below(c)]);
  return below(pid);
}

const alive = (pid: number) => {
  try {
    process.kill(pid, 0);
    return true;
  } catch {
    return false;
  }
};

/** Starts `command`, waits for the editor on a private port, sends SIGTERM to it, and reports what was left. */
async function startAndStop(command: string, args: string[]) {
  const port = await freePort();
  const proc = spawn(command, args, {
    cwd: root,
    env: { ...process.env, PORT: String(port), SDFGRAPH_START_BUILD: '0' },
    stdio: 'ignore',
  });
  started.push(proc);
  const exited = new Promise<{ code: number | null; signal: string | null }>((r) =>
    proc.on('exit', (code, signal) => r({ code, signal })),
  );
  await until(`the editor on port ${port}`, async () => (await answers(port)) === 200, 100_000);
  const children = descendants(proc.pid!);
  proc.kill('SIGTERM');
  const exit = await exited;
  return { exit, children, statusAfter: await answers(port), left: children.filter(alive) };
}

afterEach(() => {
  for (const p of started.splice(0)) if (p.exitCode === null && p.signalCode === null) p.kill('SIGKILL');
});

// Vite's first answer can take tens of seconds on two loaded cores (CI runs this beside other test files).
describe('npm start stops cleanly', { timeout: 150_000 }, () => {
  it('SIGTERM to node scripts/start.mjs stops Vite, frees the port and exits by the signal', async () => {
    const r = await startAndStop(process.execPath, ['scripts/start.mjs']);
    expect(r.children.length).toBeGreaterThanOrEqual(1);
    expect(r.exit).toEqual({ code: null, signal: 'SIGTERM' });
    expect(r.statusAfter).toBe(0);
    expect(r.left).toEqual([]);
  });

  it('SIGTERM to the npm start process reaches start.mjs and Vite', async () => {
    const r = await startAndStop('npm', ['start']);
    // npm's child is start.mjs itself (the script execs it), and Vite runs below it.
    expect(r.children.length).toBeGreaterThanOrEqual(2);
    expect(r.exit.signal ?? r.exit.code).toBeTruthy();
    expect(r.statusAfter).toBe(0);
    expect(r.left).toEqual([]);
  });
});

describe('the build runs once', () => {
  it('counts as current only when the last build is newer than everything it reads', () => {
    const dir = mkdtempSync(join(tmpdir(), 'sdfgraph-build-'));
    try {
      const at = (path: string, seconds: number) => {
        mkdirSync(dirname(join(dir, path)), { recursive: true });
        writeFileSync(join(dir, path), '');
        utimesSync(join(dir, path), seconds, seconds);
      };
      const packages = ['graph', 'compiler', 'cli'];
      writeFileSync(
        join(dir, 'tsconfig.json'),
        JSON.stringify({ files: [], references: packages.map((p) => ({ path: `packages/${p}` })) }),
      );
      utimesSync(join(dir, 'tsconfig.json'), 1000, 1000);
      for (const p of packages) at(`packages/${p}/src/index.ts`, 1000);
      at('shaders/lib/sdSphere.glsl', 1000);
      expect(buildIsCurrent(dir)).toBe(false); // never built
      for (const p of packages) at(`packages/${p}/dist/index.js`, 2000);
      at(BUILD_STAMP, 2000);
      expect(buildIsCurrent(dir)).toBe(true); // as after `npm ci` ran `prepare`
      at('shaders/lib/sdSphere.glsl', 3000);
      expect(buildIsCurrent(dir)).toBe(false); // a shader edited since
      at(BUILD_STAMP, 4000);
      at('packages/compiler/src/index.ts', 5000);
      expect(buildIsCurrent(dir)).toBe(false); // a source edited since
      at(BUILD_STAMP, 6000);
      rmSync(join(dir, 'packages/cli/dist'), { recursive: true });
      expect(buildIsCurrent(dir)).toBe(false); // an output missing
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });
});
