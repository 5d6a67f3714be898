// `npm start`: installs if needed, builds if the build is stale, and serves the editor with the default scene.
// Ctrl-C or SIGTERM stops whatever runs (the build or Vite), then this process exits the way its child did,
// so `npm start` never leaves a server answering on the port (issue 19, item 8).
// PORT picks the port (default 5173); SDFGRAPH_START_BUILD=0 skips the build (scripts/start.test.ts).
import { spawn } from 'node:child_process';
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { buildIsCurrent } from './buildState.mjs';
import { ensureInstalled } from './ensureInstalled.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const editor = join(root, 'apps/editor');
const port = process.env.PORT ?? '5173';
/** A child that ignores the forwarded signal this long is killed outright. */
const KILL_AFTER_MS = 5000;

let child = null;
let stopping = null;

for (const sig of ['SIGINT', 'SIGTERM', 'SIGHUP']) {
  process.on(sig, () => {
    stopping ??= sig;
    if (!child) process.exit(128 + signalNumber(sig));
    // A terminal's Ctrl-C reaches the child too; a signal sent to this process alone (npm forwards
    // SIGTERM only to its own child, this script) has to be passed on.
    child.kill(sig);
    setTimeout(() => child?.kill('SIGKILL'), KILL_AFTER_MS).unref();
  });
}

/** Runs a command (no shell in between to swallow signals); resolves when it exits successfully, else exits like it. */
function run(command, args, { onOutput, ...options } = {}) {
  return new Promise((resolve) => {
    child = spawn(command, args, { cwd: root, stdio: 'inherit', ...options });
    onOutput?.(child);
    child.on('exit', (code, signal) => {
      child = null;
      if (stopping || signal || code !== 0) exitLike(code, signal ?? stopping);
      else resolve();
    });
  });
}

/** Exits as the child did: by the same signal (so npm and shells report it), or with its exit code. */
function exitLike(code, signal) {
  if (!signal) process.exit(code ?? 1);
  process.removeAllListeners(signal);
  process.kill(process.pid, signal);
  // Some platforms deliver the re-raised signal late; the conventional code says the same thing.
  setTimeout(() => process.exit(128 + signalNumber(signal)), 100);
}

function signalNumber(sig) {
  return { SIGHUP: 1, SIGINT: 2, SIGTERM: 15 }[sig] ?? 1;
}

ensureInstalled(root);
if (process.env.SDFGRAPH_START_BUILD === '0' || buildIsCurrent(root)) {
  console.log('The build is up to date.');
} else {
  await run('npm', ['run', 'build']);
}

const vite = createRequire(join(editor, 'package.json'))
  .resolve('vite/package.json')
  .replace(/package\.json$/, 'bin/vite.js');
await run(process.execPath, [vite, '--host', '127.0.0.1', '--port', port, '--bypass-lock'], {
  cwd: editor,
  stdio: ['inherit', 'pipe', 'inherit'],
  onOutput(c) {
    c.stdout.on('data', (chunk) => {
      const text = chunk.toString();
      process.stdout.write(text);
      // Vite colours its URL line with ANSI escapes (ESC [ ... m); they are removed before matching.
      // eslint-disable-next-line no-control-regex
      const m = /(http:\/\/127\.0\.0\.1:\d+\/?)/.exec(text.replace(/\x1b\[[0-9;]*m/g, ''));
      if (m) console.log(`\nsdfgraph editor: ${m[1]}  (default scene loaded; Ctrl+C to stop)\n`);
    });
  },
});
