// `npm run fuzz -- [--cases N] [--seed S] ...`: the long fuzz run of the format validator and the compiler
// (packages/compiler/fuzz). Bundles the TypeScript sources with esbuild (no build needed), runs the cases
// in a supervised worker thread (a hang or crash is reported, not waited on), and saves each failing case
// under tests/fixtures/fuzz/, which the vitest fuzz suite replays.
import { build } from 'esbuild';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const out = mkdtempSync(join(tmpdir(), 'sdfgraph-fuzz-'));
const common = {
  bundle: true,
  platform: 'node',
  format: 'esm',
  target: 'node20',
  conditions: ['source'],
  logLevel: 'warning',
};
const fuzzDir = join(root, 'packages/compiler/fuzz');
try {
  await build({ ...common, entryPoints: [join(fuzzDir, 'worker.ts')], outfile: join(out, 'worker.mjs') });
  await build({
    ...common,
    stdin: {
      contents: `export { PRESETS } from '@sdfgraph/presets';\nexport { runFuzzCli } from './packages/compiler/fuzz/cli.ts';\n`,
      resolveDir: root,
      loader: 'ts',
    },
    outfile: join(out, 'main.mjs'),
  });
  const { PRESETS, runFuzzCli } = await import(pathToFileURL(join(out, 'main.mjs')).href);
  const seeds = PRESETS.map((p) => ({ id: p.id, document: p.document }));
  process.exitCode = await runFuzzCli(process.argv.slice(2), { root, workerFile: join(out, 'worker.mjs'), seeds });
} catch (e) {
  console.error(e instanceof Error ? e.message : e);
  process.exitCode = 2;
} finally {
  rmSync(out, { recursive: true, force: true });
}
