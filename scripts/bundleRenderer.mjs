// Bundles the renderer + compiler for the headless render harness (packages/renderer/src/headless/harness.ts)
// into packages/renderer/dist/harness.js, an IIFE the CLI, the Playwright tests and the benchmark load into Chromium.
import { build } from 'esbuild';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');

/** Bundles one browser entry point into a self-contained IIFE (what a page loaded by file or by Playwright needs). */
async function bundlePage(entry, outfile, minify) {
  await build({
    entryPoints: [join(root, entry)],
    outfile,
    bundle: true,
    format: 'iife',
    platform: 'browser',
    target: 'es2022',
    conditions: ['source'],
    sourcemap: false,
    minify,
    legalComments: 'none',
    logLevel: 'warning',
  });
  return outfile;
}

/** Builds the harness bundle; returns the output path. */
export function bundleHarness({ outfile = join(root, 'packages/renderer/dist/harness.js'), minify = false } = {}) {
  return bundlePage('packages/renderer/src/headless/harness.ts', outfile, minify);
}

/** Builds the GPU mesh page (packages/cli/src/gpuMesh/page.ts) into packages/cli/dist/meshPage.js; returns the path. */
export function bundleMeshPage({ outfile = join(root, 'packages/cli/dist/meshPage.js'), minify = false } = {}) {
  return bundlePage('packages/cli/src/gpuMesh/page.ts', outfile, minify);
}

/** Builds the video page (packages/cli/src/video/page.ts) into packages/cli/dist/videoPage.js; returns the path. */
export function bundleVideoPage({ outfile = join(root, 'packages/cli/dist/videoPage.js'), minify = false } = {}) {
  return bundlePage('packages/cli/src/video/page.ts', outfile, minify);
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const out = await bundleHarness();
  console.log(`bundled ${out}`);
  console.log(`bundled ${await bundleMeshPage()}`);
  console.log(`bundled ${await bundleVideoPage()}`);
}
