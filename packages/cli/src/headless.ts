/**
 * Node side of the headless render harness: launches the system Chromium through playwright-core
 * (never downloading a browser), loads packages/renderer/dist/harness.js into a page and calls its
 * `window.sdfRender`. Used by `sdfgraph render`, the benchmark and (through installHarness) the
 * Playwright visual tests.
 */
import { existsSync, readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium, type Browser, type Page } from 'playwright-core';
import { PNG } from 'pngjs';
import type { FrameStats, RenderRequest, RenderResponse, TimingResponse } from '@sdfgraph/renderer';

export type { RenderRequest, RenderResponse, TimingResponse };

/** The functions harness.js puts on the page's window. */
interface HarnessWindow {
  sdfReady?: boolean;
  sdfRender(req: RenderRequest): RenderResponse;
  sdfTime(frames: number): TimingResponse;
}

/** Flags for headless Chromium: software WebGL (SwiftShader through ANGLE), no network, no sandbox. */
export const CHROMIUM_ARGS = [
  '--headless=new',
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--no-sandbox',
  '--disable-background-networking',
  '--disable-component-update',
  '--no-first-run',
];

/** The page the harness runs in: one canvas, no margins, device scale 1. */
export const HARNESS_HTML =
  '<!doctype html><html><head><meta ' +
  'charset="utf-8"><style>html,body{margin:0;background:#000}canvas{display:block}</style></head><body><canvas ' +
  'id="sg-canvas" width="500" height="400"></canvas></body></html>';

const STAGE_TEXT = {
  document: 'invalid scene',
  shader: 'shader compile failed',
  webgl: 'WebGL unavailable',
  time: 'over the time limit',
  internal: 'internal error in the render page',
} as const satisfies Record<Extract<RenderResponse, { ok: false }>['stage'], string>;

/** A failure the user can act on (missing browser, bad harness, shader error). */
export class HarnessError extends Error {
  constructor(
    message: string,
    readonly response?: Extract<RenderResponse, { ok: false }>,
  ) {
    super(message);
  }
}

/** Where the system Chromium is: $CHROMIUM_PATH or /usr/bin/chromium. */
export function chromiumPath(): string {
  return process.env.CHROMIUM_PATH || '/usr/bin/chromium';
}

/**
 * packages/renderer/dist/harness.js (built by scripts/bundleRenderer.mjs), found by walking up from
 * this module (works from src/, dist/ and bundles); $SDFGRAPH_HARNESS overrides it.
 */
export function harnessScriptPath(): string {
  if (process.env.SDFGRAPH_HARNESS) return process.env.SDFGRAPH_HARNESS;
  let dir = dirname(fileURLToPath(import.meta.url));
  for (let i = 0; i < 8; i++) {
    if (existsSync(join(dir, 'packages', 'renderer', 'package.json')))
      return join(dir, 'packages', 'renderer', 'dist', 'harness.js');
    const parent = dirname(dir);
    if (parent === dir) break;
    dir = parent;
  }
  return join(dirname(fileURLToPath(import.meta.url)), '..', '..', 'renderer', 'dist', 'harness.js');
}

/** The harness bundle's text; builds it with esbuild when it is missing (a dev checkout). */
export async function harnessScript(): Promise<string> {
  const path = harnessScriptPath();
  if (!existsSync(path)) {
    const bundler = join(dirname(path), '..', '..', '..', 'scripts', 'bundleRenderer.mjs');
    try {
      const { bundleHarness } = (await import(bundler)) as { bundleHarness: () => Promise<string> };
      await bundleHarness();
    } catch (e) {
      throw new HarnessError(
        `the render harness ${path} is missing and could not be built (${(e as Error).message}); run \`npm run build\``,
      );
    }
  }
  return readFileSync(path, 'utf8');
}

/**
 * Loads the harness into a page (any Playwright page, e.g. the @playwright/test fixture) and waits
 * until `window.sdfRender` exists. Returns the console errors collected from then on.
 */
export async function installHarness(page: Page): Promise<{ errors: string[] }> {
  const errors: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(m.text());
  });
  page.on('pageerror', (e) => errors.push(e.message));
  await page.setContent(HARNESS_HTML);
  await page.addScriptTag({ content: await harnessScript() });
  await page.waitForFunction(() => (globalThis as unknown as HarnessWindow).sdfReady === true);
  return { errors };
}

/** One rendered image: RGBA bytes, top row first. */
export interface RenderedImage {
  width: number;
  height: number;
  data: Uint8Array;
  stats: FrameStats;
  api: 'webgl2' | 'webgl1';
  /** Whether this call compiled a shader (false when only uniforms changed since the last call). */
  compiled: boolean;
}

/** A running browser with the harness loaded. */
export interface Harness {
  browser: Browser;
  page: Page;
  /** Console errors the page printed so far. */
  errors: string[];
  /** Renders a request; throws HarnessError (with the response) on a document or shader failure. */
  render(req: RenderRequest): Promise<RenderedImage>;
  /** Times `frames` frames of the last rendered request. */
  time(frames?: number): Promise<TimingResponse>;
  close(): Promise<void>;
}

/** Starts headless Chromium with the harness; `extraArgs` go after CHROMIUM_ARGS. */
export async function launchHarness(opts: { executablePath?: string; extraArgs?: string[] } = {}): Promise<Harness> {
  const executablePath = opts.executablePath ?? chromiumPath();
  if (!existsSync(executablePath)) {
    throw new HarnessError(
      `no Chromium at ${executablePath}: install chromium or set CHROMIUM_PATH to its executable (sdfgraph never downloads a browser)`,
    );
  }
  let browser: Browser;
  try {
    // Signals are the caller's to handle (the CLI's guarded): Playwright's own SIGTERM handler closes
    // the browser under a running render, which then fails as if the page had crashed.
    browser = await chromium.launch({
      executablePath,
      args: [...CHROMIUM_ARGS, ...(opts.extraArgs ?? [])],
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
    const { errors } = await installHarness(page);
    return {
      browser,
      page,
      errors,
      async render(req) {
        const res = await page.evaluate((r) => (globalThis as unknown as HarnessWindow).sdfRender(r), req);
        if (!res.ok) throw new HarnessError(`${STAGE_TEXT[res.stage]}: ${res.error}`, res);
        return {
          width: res.width,
          height: res.height,
          data: new Uint8Array(Buffer.from(res.pixels, 'base64')),
          stats: res.stats,
          api: res.api,
          compiled: res.compiled,
        };
      },
      time: (frames = 10) => page.evaluate((n) => (globalThis as unknown as HarnessWindow).sdfTime(n), frames),
      close: () => browser.close(),
    };
  } catch (e) {
    await browser.close();
    throw e;
  }
}

/** Encodes RGBA pixels (top row first) as a PNG. */
export function encodePng(img: { width: number; height: number; data: Uint8Array }): Buffer {
  const png = new PNG({ width: img.width, height: img.height });
  png.data = Buffer.from(img.data.buffer, img.data.byteOffset, img.data.byteLength);
  return PNG.sync.write(png);
}

/** Reads the evaluation count a countEvals render wrote into pixel (x, y): R + 256 G + 65536 B. */
export function evalCountAt(img: { width: number; data: Uint8Array }, x: number, y: number): number {
  const o = (y * img.width + x) * 4;
  return img.data[o] + 256 * img.data[o + 1] + 65536 * img.data[o + 2];
}
