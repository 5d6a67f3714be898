// `npm test`: everything. Installs what is missing, builds, type-checks, lints (ESLint, Prettier --check), runs the
// unit and property tests (vitest), then the browser tests (Playwright in system Chromium).
import { execSync } from 'node:child_process';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { buildIsCurrent } from './buildState.mjs';
import { ensureInstalled } from './ensureInstalled.mjs';
import { ensureSystemDeps } from './systemDeps.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const chromium = ensureSystemDeps();
ensureInstalled(root);
const env = { ...process.env, CHROMIUM_PATH: chromium };
const run = (title, cmd) => {
  console.log(`\n=== ${title}: ${cmd}`);
  execSync(cmd, { cwd: root, stdio: 'inherit', env });
};
try {
  // `npm ci` has just built everything through `prepare`; a second full build would change nothing.
  if (buildIsCurrent(root))
    console.log('\n=== build: up to date (nothing newer than packages/renderer/dist/harness.js)');
  else run('build', 'npm run build');
  run('type-check editor', 'npx tsc -p apps/editor --noEmit');
  run('lint and format', 'npm run lint');
  run('unit and property tests', 'npx vitest run');
  run('browser tests', 'npx playwright test');
} catch {
  process.exit(1);
}
