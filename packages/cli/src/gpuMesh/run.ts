/**
 * Node side of GPU meshing: loads packages/cli/dist/meshPage.js (page.ts, built by
 * scripts/bundleRenderer.mjs; built on demand in a dev checkout) into headless Chromium and runs
 * `sdfMesh` there. For `sdfgraph mesh --gpu` and the benchmark.
 */
import { existsSync, readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium, type Browser, type Page } from 'playwright-core';
import { chromiumPath, CHROMIUM_ARGS, HarnessError } from '../headless.js';
import type { MeshPageReply, MeshPageRequest } from './protocol.js';

export type { MeshPageReply, MeshPageRequest };

/** packages/cli/dist/meshPage.js, found beside this module's package. */
function meshPagePath(): string {
  let dir = dirname(fileURLToPath(import.meta.url));
  for (let i = 0; i < 6 && !existsSync(join(dir, 'package.json')); i++) dir = dirname(dir);
  return join(dir, 'dist', 'meshPage.js');
}

async function meshPageScript(): Promise<string> {
  const path = meshPagePath();
  if (!existsSync(path)) {
    const bundler = join(dirname(path), '..', '..', '..', 'scripts', 'bundleRenderer.mjs');
    try {
      const { bundleMeshPage } = (await import(bundler)) as { bundleMeshPage: () => Promise<string> };
      await bundleMeshPage();
    } catch (e) {
      throw new HarnessError(
        `the GPU mesh page ${path} is missing and could not be built (${(e as Error).message}); run \`npm run build\``,
      );
    }
  }
  return readFileSync(path, 'utf8');
}

/** Loads the mesh page into a page (any Playwright page, e.g. a test's) and waits until `sdfMesh` exists. */
export async function installMeshPage(page: Page): Promise<void> {
  await page.setContent('<!doctype html><html><head><meta charset="utf-8"></head><body></body></html>');
  await page.addScriptTag({ content: await meshPageScript() });
  await page.waitForFunction(() => (globalThis as unknown as { sdfMeshReady?: boolean }).sdfMeshReady === true);
}

/** Runs one job on a page with the mesh page installed. */
export function meshOnPage(page: Page, req: MeshPageRequest): Promise<MeshPageReply> {
  return page.evaluate(
    (r) => (globalThis as unknown as { sdfMesh(r: MeshPageRequest): Promise<MeshPageReply> }).sdfMesh(r),
    req,
  );
}

/** A headless Chromium page with the mesh page loaded; run jobs on it, then close it. */
export interface GpuMesher {
  mesh(req: MeshPageRequest): Promise<MeshPageReply>;
  close(): Promise<void>;
}

/** Starts headless Chromium (SwiftShader WebGL2 unless the machine has a GPU Chromium uses) with the mesh page. */
export async function launchGpuMesher(opts: { executablePath?: string } = {}): Promise<GpuMesher> {
  const executablePath = opts.executablePath ?? chromiumPath();
  if (!existsSync(executablePath))
    throw new HarnessError(
      `no Chromium at ${executablePath}: install chromium or set CHROMIUM_PATH to its executable (sdfgraph never downloads a browser)`,
    );
  const browser: Browser = await chromium.launch({
    executablePath,
    args: CHROMIUM_ARGS,
    headless: true,
    handleSIGINT: false,
    handleSIGTERM: false,
    handleSIGHUP: false,
  });
  try {
    const page = await browser.newPage();
    await installMeshPage(page);
    return { mesh: (req) => meshOnPage(page, req), close: () => browser.close() };
  } catch (e) {
    await browser.close();
    throw e;
  }
}
