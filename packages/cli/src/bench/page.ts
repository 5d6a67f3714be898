import type { Page } from 'playwright-core';

/**
 * Measurements taken inside the harness page (packages/renderer/src/headless/harness.ts), through
 * `window.sdfgraph.current()`, the renderer that the last `window.sdfRender` call used.
 */

/** The few WebGL calls used here (the CLI is compiled without the DOM library). */
interface GlLike {
  readonly RENDERER: number;
  readonly VENDOR: number;
  readonly VERSION: number;
  readonly SHADING_LANGUAGE_VERSION: number;
  readonly RGBA: number;
  readonly UNSIGNED_BYTE: number;
  getExtension(
    name: 'WEBGL_debug_renderer_info',
  ): { UNMASKED_RENDERER_WEBGL: number; UNMASKED_VENDOR_WEBGL: number } | null;
  getParameter(p: number): unknown;
  readPixels(x: number, y: number, w: number, h: number, format: number, type: number, out: Uint8Array): void;
}
interface RendererLike {
  gl: GlLike;
  render(): boolean;
  setCamera(c: object): void;
  setOptions(o: object): boolean;
  stats: { timer: 'gpu' | 'cpu'; frameTimeMs: number | null };
}
interface BenchWindow {
  sdfgraph: { current(): RendererLike | null };
}

/** The GPU renderer and vendor strings the page's WebGL reports (unmasked when the browser allows). */
export async function gpuStrings(
  page: Page,
): Promise<{ renderer: string; vendor: string; version: string; shadingLanguage: string; gpuTimer: boolean }> {
  return page.evaluate(() => {
    const r = (globalThis as unknown as BenchWindow).sdfgraph.current();
    if (!r) throw new Error('render something first');
    const gl = r.gl;
    const info = gl.getExtension('WEBGL_debug_renderer_info');
    return {
      renderer: String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER)),
      vendor: String(gl.getParameter(info ? info.UNMASKED_VENDOR_WEBGL : gl.VENDOR)),
      version: String(gl.getParameter(gl.VERSION)),
      shadingLanguage: String(gl.getParameter(gl.SHADING_LANGUAGE_VERSION)),
      gpuTimer: r.stats.timer === 'gpu',
    };
  });
}

export interface FrameTiming {
  /** 'gpu': EXT_disjoint_timer_query times of the draw; 'cpu': draw + 1-pixel readback (a finish). */
  timer: 'gpu' | 'cpu';
  medianMs: number;
  samples: number[];
}

/**
 * Times `frames` frames of the current request's scene and options (right after its request). Each
 * frame is drawn and then finished by a one-pixel readPixels; with a GPU timer the draw's GPU times
 * are used instead (they arrive a few frames late, so a few extra frames are drawn to collect them).
 */
export async function timeFrames(page: Page, frames: number): Promise<FrameTiming> {
  const r = await page.evaluate((n) => {
    const rr = (globalThis as unknown as BenchWindow).sdfgraph.current();
    if (!rr) throw new Error('render something first');
    const gl = rr.gl;
    const one = new Uint8Array(4);
    rr.setOptions({ accumulate: false });
    const cpu: number[] = [];
    const gpu: number[] = [];
    const frame = () => {
      const t0 = performance.now();
      rr.setCamera({});
      rr.render();
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, one);
      const ms = performance.now() - t0;
      if (rr.stats.timer === 'gpu' && rr.stats.frameTimeMs !== null) gpu.push(rr.stats.frameTimeMs);
      return ms;
    };
    // No warm-up frame: the request that set this scene up has just drawn one.
    for (let i = 0; i < n; i++) cpu.push(frame());
    for (let i = 0; rr.stats.timer === 'gpu' && gpu.length < n && i < 8; i++) frame();
    return { cpu, gpu, timer: rr.stats.timer };
  }, frames);
  const samples = r.timer === 'gpu' && r.gpu.length > 0 ? r.gpu : r.cpu;
  const sorted = [...samples].sort((a, b) => a - b);
  return {
    timer: r.timer === 'gpu' && r.gpu.length > 0 ? 'gpu' : 'cpu',
    medianMs: sorted[Math.floor((sorted.length - 1) / 2)],
    samples,
  };
}
