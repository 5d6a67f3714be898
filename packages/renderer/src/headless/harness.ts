/**
 * Page side of the headless render harness. Bundled by scripts/bundleRenderer.mjs into
 * packages/renderer/dist/harness.js (an IIFE), loaded into a page with one <canvas id="sg-canvas">,
 * it exposes `window.sdfRender(request)` and the building blocks on `window.sdfgraph`. The CLI's
 * `render` command, the Playwright visual tests and the benchmark all drive this same code.
 */
import { compileGraph, type CompileResult } from '@sdfgraph/compiler';
import type { SceneDocument } from '@sdfgraph/graph';
import * as compiler from '@sdfgraph/compiler';
import * as renderer from '../index.js';
import { RaymarchRenderer } from '../RaymarchRenderer.js';
import { cameraFromDocument, normalizeCamera } from '../camera.js';
import { optionsFromSettings } from '../options.js';
import { sceneCodeResult } from '../sceneCodeResult.js';
import { MAX_SAMPLES, type RenderRequest, type RenderResponse, type TimingResponse } from './protocol.js';
import { drawWithinLimit } from './timeLimit.js';

interface HarnessState {
  renderer: RaymarchRenderer | null;
  webgl1: boolean;
  sceneKey: string | null;
}

const state: HarnessState = { renderer: null, webgl1: false, sceneKey: null };

function canvas(): HTMLCanvasElement {
  let c = document.getElementById('sg-canvas') as HTMLCanvasElement | null;
  if (!c) {
    c = document.createElement('canvas');
    c.id = 'sg-canvas';
    document.body.appendChild(c);
  }
  return c;
}

/** The page's renderer, created on first use (and again when the WebGL version changes). */
function ensureRenderer(webgl1: boolean): RaymarchRenderer {
  if (state.renderer && state.webgl1 === webgl1) return state.renderer;
  state.renderer?.dispose();
  const old = document.getElementById('sg-canvas');
  old?.remove();
  state.renderer = new RaymarchRenderer(canvas(), { webgl1, preserveDrawingBuffer: true });
  state.renderer.setOptions({ controls: 'none', adaptiveResolution: false });
  state.webgl1 = webgl1;
  state.sceneKey = null;
  return state.renderer;
}

function base64(bytes: Uint8Array): string {
  let s = '';
  for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(s);
}

/** Renders a request and returns its pixels; the renderer (and its compiled program) is reused across calls. */
export function sdfRender(req: RenderRequest): RenderResponse {
  try {
    return renderRequest(req);
  } catch (e) {
    return { ok: false, stage: 'internal', error: (e as Error).stack ?? String(e), problems: [] };
  }
}

function renderRequest(req: RenderRequest): RenderResponse {
  let r: RaymarchRenderer;
  try {
    r = ensureRenderer(!!req.webgl1);
  } catch (e) {
    return { ok: false, stage: 'webgl', error: (e as Error).message, problems: [] };
  }
  let result: CompileResult;
  let doc: SceneDocument | null = null;
  if (req.doc !== undefined) {
    result = compileGraph(req.doc, { target: r.api });
    if (!result.ok) {
      const problems = result.diagnostics
        .filter((d) => d.severity === 'error')
        .map((d) => ({ message: `${d.path}: ${d.message}`, line: null, sceneLine: null, nodeId: d.nodeId ?? null }));
      return {
        ok: false,
        stage: 'document',
        error: problems.map((p) => p.message).join('\n') || 'invalid document',
        problems,
      };
    }
    doc = req.doc as SceneDocument;
  } else if (req.scene) {
    result = sceneCodeResult(req.scene);
  } else {
    return { ok: false, stage: 'document', error: 'request has neither doc nor scene', problems: [] };
  }

  const [w, h] = req.size ?? [500, 400];
  const size: [number, number] = [Math.max(1, Math.round(w)), Math.max(1, Math.round(h))];
  r.setSize(size[0], size[1]);
  r.setTime(req.time ?? 0);
  const fromDoc = optionsFromSettings(doc?.render).options;
  r.setOptions({
    ...renderer.DEFAULT_RENDER_OPTIONS,
    controls: 'none',
    adaptiveResolution: false,
    ...fromDoc,
    ...req.options,
  });
  r.setCamera(normalizeCamera(req.camera, cameraFromDocument(doc ?? undefined)));

  // Same scene code -> same program: only the uniforms change (what the editor does on a slider).
  // A document's code and the same code sent as a scene are kept apart: their uniforms are packed
  // differently (a scene brings its own, fixed values).
  const key = `${doc ? 'doc' : 'scene'}\n${result.sceneCode}`;
  let compiled = false;
  if (key !== state.sceneKey) {
    if (!r.setScene(result, doc)) {
      state.sceneKey = null;
      const report = r.lastError;
      return {
        ok: false,
        stage: 'shader',
        error: report?.log ?? 'shader compile failed',
        problems: report?.problems ?? [],
      };
    }
    state.sceneKey = key;
    compiled = true;
  } else if (doc) {
    r.updateParams(doc);
  } else {
    r.setPackedUniforms(result.packUniforms(null as never, req.time ?? 0));
  }
  r.setTime(req.time ?? 0);

  const samples = Math.max(1, Math.min(MAX_SAMPLES, Math.round(req.samples ?? 1)));
  r.setOptions({ maxFrames: samples });
  if (req.timeLimitMs === undefined) drawSamples(r, samples);
  else {
    const late = drawWithinLimit(r, samples, req.timeLimitMs, size);
    if (late) return { ok: false, stage: 'time', error: late, problems: [] };
  }
  const px = r.readPixels();
  return {
    ok: true,
    width: px.width,
    height: px.height,
    pixels: base64(px.data),
    stats: r.stats,
    api: r.api,
    compiled,
    camera: r.getCamera(),
    options: r.getOptions(),
  };
}

function drawSamples(r: RaymarchRenderer, samples: number): void {
  for (let i = 0; i < samples; i++) r.render();
}

/** Times frames of the scene set by the last sdfRender call (for the benchmark). */
export function sdfTime(frames = 10): TimingResponse {
  const r = state.renderer;
  if (!r) throw new Error('call sdfRender first');
  const gl = r.gl;
  const one = new Uint8Array(4);
  r.setOptions({ accumulate: false });
  r.render();
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, one);
  const t0 = performance.now();
  for (let i = 0; i < frames; i++) {
    r.setCamera({});
    r.render();
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, one);
  }
  const totalMs = performance.now() - t0;
  return { frames, totalMs, msPerFrame: totalMs / frames, gpuMs: r.stats.timer === 'gpu' ? r.stats.frameTimeMs : null };
}

declare global {
  interface Window {
    sdfRender: typeof sdfRender;
    sdfTime: typeof sdfTime;
    sdfgraph: {
      compiler: typeof compiler;
      renderer: typeof renderer;
      current: () => RaymarchRenderer | null;
      reset: () => void;
    };
    sdfReady: boolean;
  }
}

window.sdfRender = sdfRender;
window.sdfTime = sdfTime;
window.sdfgraph = {
  compiler,
  renderer,
  current: () => state.renderer,
  reset: () => {
    state.renderer?.dispose();
    state.renderer = null;
    state.sceneKey = null;
  },
};
window.sdfReady = true;
