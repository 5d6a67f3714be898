import type { SceneDocument } from '@sdfgraph/graph';
import type { RaymarchRenderer } from '../RaymarchRenderer.js';
import type { CameraState } from '../camera.js';
import { frameTime, sceneAt, type FrameRange } from './frames.js';
import type { FrameSink } from './videoSink.js';

/** What renderAnimation draws: a document whose scene the renderer already has (setScene), seen from `camera`. */
export interface AnimationJob {
  doc: SceneDocument;
  camera: CameraState;
  range: FrameRange;
  /** Progressive samples blended per frame (anti-aliasing), 1 or more. */
  samples: number;
}

/** Progress and cancelling for renderAnimation. */
export interface AnimationProgress {
  signal?: AbortSignal;
  /** Frames done so far, fractional inside a frame (for a progress bar). */
  onProgress?: (framesDone: number) => void;
}

/**
 * Renders every frame of `job.range` on the renderer (set up with the job's scene and size) and hands
 * each to `sink`. Frame i shows timeline time start + i / fps: keyframes through applyAnimation and the
 * Time node through setTime, never the wall clock, so a slow machine gives the same video, only later.
 * Each frame is drawn in tiles with yields (renderFrames), so the page answers meanwhile. `signal`
 * cancels: the sink is cancelled and the promise rejects with an AbortError. Resolves to the sink's file.
 */
export async function renderAnimation(
  renderer: RaymarchRenderer,
  job: AnimationJob,
  sink: FrameSink,
  { signal, onProgress }: AnimationProgress = {},
): Promise<Uint8Array> {
  try {
    for (let i = 0; i < job.range.count; i++) {
      const frame = sceneAt(job.doc, frameTime(job.range, i), job.camera);
      renderer.updateParams(frame.doc);
      renderer.setCamera(frame.camera);
      renderer.setTime(frame.time);
      await renderer.renderFrames(job.samples, {
        signal,
        onProgress: (done) => onProgress?.(i + done / job.samples),
      });
      if (signal?.aborted) throw new DOMException('The export was cancelled.', 'AbortError');
      await sink.add(i);
      onProgress?.(i + 1);
    }
    if (signal?.aborted) throw new DOMException('The export was cancelled.', 'AbortError');
    return await sink.finish();
  } catch (e) {
    await sink.cancel().catch(() => {});
    throw e;
  }
}
