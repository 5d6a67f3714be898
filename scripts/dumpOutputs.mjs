// `node scripts/dumpOutputs.mjs [dir] [--hashes file]`: writes every compiler output of every preset
// (packages/presets/src/outputs.ts: each target, bake, culling style and variant, the scene's packed
// uniforms and CPU samples) to `dir` (default /tmp/sdfgraph-outputs), one file each, so that two trees can be
// diffed. With --hashes it also writes the SHA-256 list the byte-identical test compares against
// (packages/presets/golden/outputs.sha256). Bundles the TypeScript sources with esbuild: no build needed.
import { build } from 'esbuild';
import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const args = process.argv.slice(2);
const hashAt = args.indexOf('--hashes');
const hashFile = hashAt >= 0 ? args.splice(hashAt, 2)[1] : null;
const dir = args[0] ?? '/tmp/sdfgraph-outputs';
const tmp = mkdtempSync(join(tmpdir(), 'sdfgraph-outputs-'));
try {
  const outfile = join(tmp, 'outputs.mjs');
  await build({
    entryPoints: [join(root, 'packages/presets/src/outputs.ts')],
    bundle: true,
    platform: 'node',
    format: 'esm',
    target: 'node20',
    conditions: ['source'],
    logLevel: 'warning',
    outfile,
  });
  const { presetOutputs, outputHashes } = await import(pathToFileURL(outfile).href);
  const outputs = presetOutputs();
  mkdirSync(dir, { recursive: true });
  for (const { name, text } of outputs) writeFileSync(join(dir, `${name}.txt`), text);
  if (hashFile) writeFileSync(hashFile, outputHashes(outputs));
  console.log(`${outputs.length} outputs written to ${dir}${hashFile ? `, hashes to ${hashFile}` : ''}`);
} catch (e) {
  console.error(e instanceof Error ? e.message : e);
  process.exitCode = 1;
} finally {
  rmSync(tmp, { recursive: true, force: true });
}
