import type { SceneDocument } from '@sdfgraph/graph';
import type { CameraState, RenderOptions } from '@sdfgraph/renderer';
import type { FrameRange, VideoFormat } from '@sdfgraph/renderer/video';

/** One animation render for the video page (page.ts): the scene, how to view it, which frames, into what. */
export interface VideoPageRequest {
  doc: SceneDocument;
  /** Over the document's `render` block, over the defaults. */
  options: Partial<RenderOptions>;
  /** Over the document's `camera`. */
  camera?: Partial<CameraState>;
  size: [number, number];
  samples: number;
  range: FrameRange;
  /** A video file, or 'png': each frame's pixels handed to the Node side through `sdfVideoFrame`. */
  output: VideoFormat | 'png';
}

/** The page's answer: the file (video, base64) and its codec, or what went wrong and at which stage. */
export type VideoPageReply =
  | { ok: true; bytes: string | null; codec: string | null; api: 'webgl2' | 'webgl1' }
  | { ok: false; stage: 'document' | 'shader' | 'webgl' | 'codec' | 'internal'; error: string };

/** The functions the Node side exposes to the page (Playwright exposeFunction). */
export interface VideoPageBindings {
  /** A PNG frame's pixels: RGBA, top row first, base64; resolves once written. */
  sdfVideoFrame(index: number, width: number, height: number, rgba: string): Promise<void>;
  /** Frames done so far. */
  sdfVideoProgress(done: number): void;
}
