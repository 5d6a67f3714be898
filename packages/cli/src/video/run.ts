/**
 * Node side of `sdfgraph render --frames`: loads packages/cli/dist/videoPage.js (page.ts, built by
 * scripts/bundleRenderer.mjs; built on demand in a dev checkout) into headless Chromium at a secure
 * origin and runs `sdfVideo` there.
 */
import { existsSync, readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium, type Browser, type Page } from 'playwright-core';
import { chromiumPath, CHROMIUM_ARGS, HarnessError } from '../headless.js';
import type { VideoPageBindings, VideoPageReply, VideoPageRequest } from './protocol.js';

export type { VideoPageReply, VideoPageRequest };

/**
 * The page's address. WebCodecs exists only in secure contexts and about:blank is not one, while
 * http://localhost is; Playwright answers the request itself (page.route), so nothing listens there.
 */
const PAGE_URL = 'http://localhost/sdfgraph-video.html';
const PAGE_HTML = '<!doctype html><html><head><meta charset="utf-8"></head><body></body></html>';

/** packages/cli/dist/videoPage.js, found beside this module's package. */
function videoPagePath(): string {
  let dir = dirname(fileURLToPath(import.meta.url));
  for (let i = 0; i < 6 && !existsSync(join(dir, 'package.json')); i++) dir = dirname(dir);
  return join(dir, 'dist', 'videoPage.js');
}

async function videoPageScript(): Promise<string> {
  const path = videoPagePath();
  if (!existsSync(path)) {
    const bundler = join(dirname(path), '..', '..', '..', 'scripts', 'bundleRenderer.mjs');
    try {
      const { bundleVideoPage } = (await import(bundler)) as { bundleVideoPage: () => Promise<string> };
      await bundleVideoPage();
    } catch (e) {
      throw new HarnessError(
        `the video page ${path} is missing and could not be built (${(e as Error).message}); run \`npm run build\``,
      );
    }
  }
  return readFileSync(path, 'utf8');
}

/** Where the page's frames and progress go (Node side). */
export type VideoPageHandlers = VideoPageBindings;

/**
 * Loads the video page into a page (any Playwright page, e.g. a test's) at the secure address, with
 * `handlers` exposed to it, and waits until `sdfVideo` exists.
 */
export async function installVideoPage(page: Page, handlers: VideoPageHandlers): Promise<void> {
  await page.route(PAGE_URL, (route) => route.fulfill({ contentType: 'text/html', body: PAGE_HTML }));
  await page.exposeFunction('sdfVideoFrame', handlers.sdfVideoFrame);
  await page.exposeFunction('sdfVideoProgress', handlers.sdfVideoProgress);
  await page.goto(PAGE_URL);
  await page.addScriptTag({ content: await videoPageScript() });
  await page.waitForFunction(() => (globalThis as unknown as { sdfVideoReady?: boolean }).sdfVideoReady === true);
}

/** Runs one job on a page with the video page installed. */
export function videoOnPage(page: Page, req: VideoPageRequest): Promise<VideoPageReply> {
  return page.evaluate(
    (r) => (globalThis as unknown as { sdfVideo(r: VideoPageRequest): Promise<VideoPageReply> }).sdfVideo(r),
    req,
  );
}

/** A headless Chromium with the video page loaded; render, then close it. */
export interface VideoRenderer {
  render(req: VideoPageRequest): Promise<VideoPageReply>;
  close(): Promise<void>;
}

/** Starts headless Chromium (SwiftShader WebGL2 unless the machine has a GPU Chromium uses) with the video page. */
export async function launchVideoRenderer(handlers: VideoPageHandlers): Promise<VideoRenderer> {
  const executablePath = chromiumPath();
  if (!existsSync(executablePath))
    throw new HarnessError(
      `no Chromium at ${executablePath}: install chromium or set CHROMIUM_PATH to its executable (sdfgraph never downloads a browser)`,
    );
  let browser: Browser;
  try {
    // Signals are the caller's (the CLI's guarded), as in launchHarness.
    browser = await chromium.launch({
      executablePath,
      args: CHROMIUM_ARGS,
      headless: true,
      handleSIGINT: false,
      handleSIGTERM: false,
      handleSIGHUP: false,
    });
  } catch (e) {
    throw new HarnessError(`could not start Chromium at ${executablePath}: ${(e as Error).message.split('\n')[0]}`);
  }
  try {
    const page = await browser.newPage({ viewport: { width: 800, height: 600 }, deviceScaleFactor: 1 });
    await installVideoPage(page, handlers);
    return { render: (req) => videoOnPage(page, req), close: () => browser.close() };
  } catch (e) {
    await browser.close();
    throw e;
  }
}
