/**
 * Page side of `sdfgraph render --frames`: bundled by scripts/bundleRenderer.mjs into
 * packages/cli/dist/videoPage.js (an IIFE) and loaded by run.ts into headless Chromium at a secure
 * origin (WebCodecs exists only there). It renders an animation with the editor's export loop
 * (renderAnimation from @sdfgraph/renderer/video) and returns the WebM/MP4 file, or hands each frame's
 * pixels to Node for PNGs. Written against globalThis so that it type-checks with the CLI's Node libraries.
 */
import { compileGraph } from '@sdfgraph/compiler';
import {
  RaymarchRenderer,
  DEFAULT_RENDER_OPTIONS,
  cameraFromDocument,
  normalizeCamera,
  optionsFromSettings,
} from '@sdfgraph/renderer';
import { createVideoSink, renderAnimation, videoCodecFor, type FrameSink } from '@sdfgraph/renderer/video';
import type { VideoPageBindings, VideoPageReply, VideoPageRequest } from './protocol.js';

const bindings = globalThis as unknown as VideoPageBindings;

type Canvas = ConstructorParameters<typeof RaymarchRenderer>[0];
const page = globalThis as unknown as {
  document: { createElement(tag: 'canvas'): Canvas & { width: number; height: number } };
};

async function sdfVideo(req: VideoPageRequest): Promise<VideoPageReply> {
  const [width, height] = req.size;
  const canvas = page.document.createElement('canvas');
  canvas.width = width;
  canvas.height = height;
  let renderer: RaymarchRenderer;
  try {
    renderer = new RaymarchRenderer(canvas, { preserveDrawingBuffer: true });
  } catch (e) {
    return { ok: false, stage: 'webgl', error: (e as Error).message };
  }
  const result = compileGraph(req.doc, { target: renderer.api });
  if (!result.ok) {
    renderer.dispose();
    const lines = result.diagnostics.filter((d) => d.severity === 'error').map((d) => `${d.path}: ${d.message}`);
    return { ok: false, stage: 'document', error: lines.join('\n') || 'invalid document' };
  }
  try {
    renderer.setOptions({
      ...DEFAULT_RENDER_OPTIONS,
      ...optionsFromSettings(req.doc.render).options,
      ...req.options,
      controls: 'none',
      adaptiveResolution: false,
      pixelRatio: 1,
      accumulate: req.samples > 1,
      maxFrames: req.samples,
    });
    renderer.setSize(width, height);
    if (!renderer.setScene(result, req.doc))
      return { ok: false, stage: 'shader', error: renderer.lastError?.log ?? 'shader compile failed' };
    const camera = normalizeCamera(req.camera, cameraFromDocument(req.doc));
    const codec = req.output === 'png' ? null : await videoCodecFor(req.output, { width, height, fps: req.range.fps });
    if (req.output !== 'png' && !codec)
      return {
        ok: false,
        stage: 'codec',
        error: `this Chromium has no WebCodecs encoder for ${req.output} at ${width}x${height}; try -o OUT.webm, or DIR/ for PNG frames`,
      };
    const sink =
      req.output === 'png'
        ? pngSink(renderer)
        : await createVideoSink(canvas, { format: req.output, codec: codec!, fps: req.range.fps });
    const job = { doc: req.doc, camera, range: req.range, samples: req.samples };
    let shown = -1;
    const bytes = await renderAnimation(renderer, job, sink, {
      onProgress: (done) => {
        // Whole frames only: one message a frame is plenty for a terminal.
        if (Math.floor(done) > shown) bindings.sdfVideoProgress((shown = Math.floor(done)));
      },
    });
    return { ok: true, bytes: req.output === 'png' ? null : base64(bytes), codec, api: renderer.api };
  } catch (e) {
    return { ok: false, stage: 'internal', error: (e as Error).stack ?? String(e) };
  } finally {
    renderer.dispose();
  }
}

/** Each frame's pixels to Node (which writes the PNG with the same encoder as `sdfgraph render`). */
function pngSink(renderer: RaymarchRenderer): FrameSink {
  return {
    async add(index) {
      const px = renderer.readPixels();
      await bindings.sdfVideoFrame(index, px.width, px.height, base64(px.data));
    },
    finish: async () => new Uint8Array(0),
    cancel: async () => {},
  };
}

function base64(bytes: Uint8Array): string {
  let s = '';
  for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(s);
}

(globalThis as unknown as { sdfVideo: typeof sdfVideo; sdfVideoReady: boolean }).sdfVideo = sdfVideo;
(globalThis as unknown as { sdfVideoReady: boolean }).sdfVideoReady = true;
