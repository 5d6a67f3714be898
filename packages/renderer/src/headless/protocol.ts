import type { FrameStats } from '../RaymarchRenderer.js';
import type { CameraState } from '../camera.js';
import type { RenderOptions } from '../options.js';
import type { SceneCodeInput } from '../sceneCodeResult.js';
import type { ShaderProblem } from '../shaderErrors.js';

/** What the headless harness page (harness.ts, window.sdfRender / window.sdfTime) accepts and returns. */

/**
 * The most progressive frames one render blends: the editor's export dialog allows no more, so a
 * headless render is never heavier in samples than one the editor can start.
 */
export const MAX_SAMPLES = 256;

/** One render: a document (compiled in the page) or hand-written scene code, and how to view it. */
export interface RenderRequest {
  doc?: unknown;
  scene?: SceneCodeInput;
  /** Over the document's `render` block, over the defaults. */
  options?: Partial<RenderOptions>;
  /** Over the document's `camera`, over the defaults. */
  camera?: Partial<CameraState>;
  /** Drawing-buffer size in pixels; default 500 x 400 (the paper's). */
  size?: [number, number];
  time?: number;
  /** Progressive frames to blend (jittered AA and lens samples), 1..MAX_SAMPLES; default 1. */
  samples?: number;
  /**
   * Milliseconds the render may take. When small probe frames predict a longer render, or the
   * samples drawn so far have used it up, the page answers stage 'time' instead of drawing on.
   */
  timeLimitMs?: number;
  /** Use the WebGL1 path. */
  webgl1?: boolean;
}

export type RenderResponse =
  | {
      ok: true;
      width: number;
      height: number;
      /** RGBA, top row first, base64. */ pixels: string;
      stats: FrameStats;
      api: 'webgl2' | 'webgl1';
      compiled: boolean;
      camera: CameraState;
      options: RenderOptions;
    }
  | {
      ok: false;
      stage: 'document' | 'shader' | 'webgl' | 'time' | 'internal';
      error: string;
      problems: ShaderProblem[];
    };

/** Timing of `frames` back-to-back frames, each made to finish by a one-pixel read. */
export interface TimingResponse {
  frames: number;
  totalMs: number;
  msPerFrame: number;
  gpuMs: number | null;
}
