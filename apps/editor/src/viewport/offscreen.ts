import { compileGraph, type CompileResult } from '@sdfgraph/compiler';
import type { SceneDocument } from '@sdfgraph/graph';
import { RaymarchRenderer, type CameraState, type RenderFramesOptions, type RenderOptions } from '@sdfgraph/renderer';

export interface OffscreenJob {
  doc: SceneDocument;
  options: Partial<RenderOptions>;
  camera: CameraState;
  width: number;
  height: number;
  /** Progressive frames to blend (anti-aliasing); 1 for a quick preview. */
  frames: number;
  /** `doc` compiled for webgl2, where the caller has it (the live view's): then nothing is compiled here. */
  compiled?: CompileResult | null;
  /** What Time nodes read (sg_time), in seconds; default 0. */
  time?: number;
}

/**
 * Renders a document at an exact pixel size on a canvas of its own (its own WebGL context, so the
 * live view is never resized), and returns that canvas. Throws when the scene does not compile.
 */
export function renderOffscreen(
  job: OffscreenJob,
  reuse?: { canvas: HTMLCanvasElement; renderer: RaymarchRenderer },
): HTMLCanvasElement {
  const canvas = reuse?.canvas ?? document.createElement('canvas');
  const renderer = reuse?.renderer ?? new RaymarchRenderer(canvas, { preserveDrawingBuffer: true });
  try {
    prepare(renderer, canvas, job);
    for (let i = 0; i < job.frames; i++) renderer.render();
    renderer.readPixels();
  } finally {
    if (!reuse) renderer.dispose();
  }
  return canvas;
}

/** A renderer on a canvas of its own for Export PNG, made when the dialog opens (see exportImage). */
export interface Exporter {
  canvas: HTMLCanvasElement;
  renderer: RaymarchRenderer;
}

/**
 * Makes the export's renderer and starts compiling the job's scene in the background, so that
 * while the user picks a size the driver links the program (without KHR_parallel_shader_compile
 * the first use of a program waits for its link). Throws when the scene does not compile.
 */
export function createExporter(job: OffscreenJob): Exporter {
  const canvas = document.createElement('canvas');
  // Live: compiles run in the background (renderFrames waits for them).
  const renderer = new RaymarchRenderer(canvas, { preserveDrawingBuffer: true, live: true });
  try {
    prepare(renderer, canvas, job);
  } catch (e) {
    renderer.dispose();
    throw e;
  }
  return { canvas, renderer };
}

/**
 * renderOffscreen for big images (Export PNG): samples one at a time, in tiles, yielding to the
 * event loop between them, so the page keeps answering, `onProgress` can move a bar and `signal`
 * can cancel (the promise then rejects with an AbortError). The program compiled by createExporter
 * comes from the renderer's cache when the scene is unchanged. Resolves to the finished canvas.
 */
export async function exportImage(
  exporter: Exporter,
  job: OffscreenJob,
  progress: RenderFramesOptions = {},
): Promise<HTMLCanvasElement> {
  prepare(exporter.renderer, exporter.canvas, job);
  await exporter.renderer.renderFrames(job.frames, progress);
  return exporter.canvas;
}

/** Points an exporter at a job (size, options, camera, scene) without drawing: Export video then draws each frame. */
export function prepareExporter(exporter: Exporter, job: OffscreenJob): void {
  prepare(exporter.renderer, exporter.canvas, job);
}

/** Sizes the canvas, sets options and camera, and compiles the job's scene (throws when it does not compile). */
function prepare(renderer: RaymarchRenderer, canvas: HTMLCanvasElement, job: OffscreenJob): void {
  canvas.width = job.width;
  canvas.height = job.height;
  renderer.setOptions({
    ...job.options,
    pixelRatio: 1,
    adaptiveResolution: false,
    accumulate: job.frames > 1,
    maxFrames: Math.max(1, job.frames),
    controls: 'none',
  });
  renderer.setSize(job.width, job.height);
  renderer.setCamera(job.camera);
  renderer.setTime(job.time ?? 0);
  const result = job.compiled ?? compileGraph(job.doc, { target: 'webgl2' });
  if (!result.ok || !renderer.setScene(result, job.doc))
    throw new Error(result.diagnostics[0]?.message ?? 'The scene shader did not compile.');
}
