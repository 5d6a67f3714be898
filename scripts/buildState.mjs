// Whether `npm run build` has nothing to do: `npm start` on a fresh clone follows `npm ci`, whose
// `prepare` script has just built everything, and building again cost a second full build (issue 19, item 8).
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { join } from 'node:path';

/**
 * The package folders `tsc -b` builds: the root tsconfig's references, such as `packages/graph`. A
 * reference may name a config file (packages/compiler/tsconfig.support.json, which only type-checks):
 * its folder is the package, already listed.
 */
export function builtPackages(root) {
  const config = JSON.parse(readFileSync(join(root, 'tsconfig.json'), 'utf8'));
  return [...new Set((config.references ?? []).map((r) => r.path.replace(/\/[^/]+\.json$/, '')))];
}

/** What the build reads, besides the packages: the shader library and the build's own scripts and config. */
const INPUTS = ['shaders', 'tsconfig.json', 'package.json', 'scripts/embedShaders.mjs', 'scripts/bundleRenderer.mjs'];

/** Written last by every build (scripts/bundleRenderer.mjs always writes it), so its time is the build's end. */
export const BUILD_STAMP = 'packages/renderer/dist/harness.js';

/** Newest modification time (ms) of a file, or of any file under a folder; `dist` and `node_modules` are outputs. */
export function newestMtime(path) {
  const st = statSync(path, { throwIfNoEntry: false });
  if (!st) return 0;
  if (!st.isDirectory()) return st.mtimeMs;
  let newest = 0;
  for (const e of readdirSync(path, { withFileTypes: true })) {
    if (e.name === 'dist' || e.name === 'node_modules') continue;
    newest = Math.max(newest, newestMtime(join(path, e.name)));
  }
  return newest;
}

/**
 * True when the last build is newer than every file it reads and every package has its `dist`: then
 * `npm run build` would produce the same files. Errs towards building (any touched file counts).
 */
export function buildIsCurrent(root) {
  const stamp = statSync(join(root, BUILD_STAMP), { throwIfNoEntry: false });
  if (!stamp) return false;
  const packages = builtPackages(root);
  if (packages.some((p) => !existsSync(join(root, p, 'dist')))) return false;
  const inputs = [...INPUTS, ...packages];
  return inputs.every((p) => newestMtime(join(root, p)) <= stamp.mtimeMs);
}
