import type { Page } from '@playwright/test';
import { normalizeOptions, type RenderOptions } from '@sdfgraph/renderer';
import { PNG } from 'pngjs';
import type { RenderRequest, RenderResponse } from '../../packages/cli/src/headless';
import { installHarness } from '../../packages/cli/src/headless';
import { expect, test as editorTest } from '../fixtures';

/** One rendered image: RGBA bytes, top row first (what window.sdfRender returns, decoded). */
export interface Image {
  width: number;
  height: number;
  data: Uint8Array;
}

/** A render that succeeded, with the harness's stats. */
export type Rendered = Image & { res: Extract<RenderResponse, { ok: true }> };

/** The render page shared by every test of a worker: one page, one renderer, programs reused. */
export interface RenderHarness {
  page: Page;
  /** Console errors and page errors printed by the render page since it was opened. */
  errors: string[];
  /** Renders, failing the test with the harness's message when the render does not succeed. */
  render(req: RenderRequest): Promise<Rendered>;
  /**
   * Like render, but the same request (options compared after normalisation, so `{}` and the
   * explicit defaults are one request) renders once per worker. For comparisons that share a
   * baseline image; never for tests that look at stats or at the canvas afterwards.
   */
  renderOnce(req: RenderRequest): Promise<Rendered>;
  /** Renders and returns the raw response (for tests that expect a failure). */
  request(req: RenderRequest): Promise<RenderResponse>;
}

/**
 * The visual tests' fixture: the editor tests' `test` (fixtures.ts: any console error fails the
 * test) plus a worker-scoped render harness page (packages/renderer/dist/harness.js, the page
 * `sdfgraph render` uses). Console errors of that page fail the test that caused them.
 */
export const test = editorTest.extend<{ harnessConsole: void }, { harness: RenderHarness }>({
  harness: [
    async ({ browser }, use) => {
      const page = await browser.newPage({ viewport: { width: 800, height: 600 }, deviceScaleFactor: 1 });
      // @playwright/test's Page and playwright-core's are the same class; the cast bridges two copies of its type.
      const { errors } = await installHarness(page as never);
      const request = (req: RenderRequest) =>
        page.evaluate((r) => (window as unknown as { sdfRender(r: RenderRequest): RenderResponse }).sdfRender(r), req);
      const render = async (req: RenderRequest): Promise<Rendered> => {
        const res = await request(req);
        if (!res.ok) throw new Error(`render failed (${res.stage}): ${res.error}`);
        return { width: res.width, height: res.height, data: new Uint8Array(Buffer.from(res.pixels, 'base64')), res };
      };
      const once = new Map<string, Promise<Rendered>>();
      const renderOnce = (req: RenderRequest) => {
        // Options as the harness merges them: defaults, then the document's render block, then the request's.
        const fromDoc = normalizeOptions(
          ((req.doc as { render?: object } | undefined)?.render ?? {}) as Partial<RenderOptions>,
        );
        const options = normalizeOptions((req.options ?? {}) as Partial<RenderOptions>, fromDoc);
        const key = JSON.stringify([
          req.doc ?? null,
          req.scene ?? null,
          options,
          req.camera ?? null,
          req.size ?? null,
          req.time ?? 0,
          req.samples ?? 1,
          !!req.webgl1,
        ]);
        if (!once.has(key)) once.set(key, render(req));
        return once.get(key)!;
      };
      await use({ page, errors, request, render, renderOnce });
      await page.close();
    },
    { scope: 'worker' },
  ],
  harnessConsole: [
    async ({ harness }, use) => {
      const before = harness.errors.length;
      await use();
      expect(harness.errors.slice(before), 'console errors in the render page').toEqual([]);
    },
    { auto: true },
  ],
});

export { expect };

/** PNG bytes of an image (for toMatchSnapshot, which compares decoded pixels). */
export function pngOf(img: Image): Buffer {
  const png = new PNG({ width: img.width, height: img.height });
  png.data = Buffer.from(img.data);
  return PNG.sync.write(png);
}

/** Decodes a PNG file's bytes. */
export function decodePng(bytes: Buffer): Image {
  const png = PNG.sync.read(bytes);
  return { width: png.width, height: png.height, data: new Uint8Array(png.data) };
}

/** RGB of pixel (x, y), y counted from the top. */
export function rgb(img: Image, x: number, y: number): [number, number, number] {
  const o = (y * img.width + x) * 4;
  return [img.data[o], img.data[o + 1], img.data[o + 2]];
}

/** Rec. 601 luma of pixel (x, y), 0..255. */
export function luma(img: Image, x: number, y: number): number {
  const [r, g, b] = rgb(img, x, y);
  return 0.299 * r + 0.587 * g + 0.114 * b;
}

/** Largest per-channel difference at (x, y). */
export function channelDiff(a: Image, b: Image, x: number, y: number): number {
  const o = (y * a.width + x) * 4;
  return Math.max(
    Math.abs(a.data[o] - b.data[o]),
    Math.abs(a.data[o + 1] - b.data[o + 1]),
    Math.abs(a.data[o + 2] - b.data[o + 2]),
  );
}

/** A set of pixels, as [x, y] pairs. */
export type Region = [number, number][];

/** Pixels of `w` x `h` for which `inside(x, y)` holds. */
export function region(w: number, h: number, inside: (x: number, y: number) => boolean): Region {
  const out: Region = [];
  for (let y = 0; y < h; y++) for (let x = 0; x < w; x++) if (inside(x, y)) out.push([x, y]);
  return out;
}

/** Over a region: the largest and mean per-channel difference and how many pixels differ at all. */
export function diffStats(
  a: Image,
  b: Image,
  r: Region,
): { max: number; mean: number; changed: number; count: number } {
  let max = 0;
  let sum = 0;
  let changed = 0;
  for (const [x, y] of r) {
    const d = channelDiff(a, b, x, y);
    max = Math.max(max, d);
    sum += d;
    if (d > 0) changed++;
  }
  return { max, mean: r.length ? sum / r.length : 0, changed, count: r.length };
}

/** Mean luma of a region. */
export function meanLuma(img: Image, r: Region): number {
  let s = 0;
  for (const [x, y] of r) s += luma(img, x, y);
  return r.length ? s / r.length : NaN;
}

/** Inverse of the template's display gamma: 8-bit colour channel -> linear value. */
export function toLinear(v: number, gamma = 2.2): number {
  return Math.pow(v / 255, gamma);
}

/** Template display gamma: linear value -> 8-bit channel. */
export function toByte(linear: number, gamma = 2.2): number {
  return Math.round(255 * Math.pow(Math.max(linear, 0), 1 / gamma));
}
