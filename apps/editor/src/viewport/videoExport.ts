import { zipSync } from 'fflate';
import type { FrameRange, FrameSink, VideoCodec, VideoFormat } from '@sdfgraph/renderer/video';
import type { Exporter, OffscreenJob } from './offscreen';

/** What Export video writes: a WebM or MP4 file, or every frame as a PNG in one zip. */
export type AnimationFormat = VideoFormat | 'zip';

/** The dialog's choices. */
export interface AnimationSettings {
  format: AnimationFormat;
  /** Seconds on the timeline: frames cover [start, end). */
  start: number;
  end: number;
  fps: number;
  width: number;
  height: number;
  /** Progressive samples per frame (anti-aliasing). */
  samples: number;
}

/** Largest side of an exported video (H.264 level 5.1 reaches 4096). */
export const MAX_VIDEO_SIDE = 4096;

/** The export module, loaded when the dialog opens: the muxer stays out of the editor's first load. */
export type VideoModule = typeof import('@sdfgraph/renderer/video');

/**
 * The frames the settings describe, or a sentence saying what to change (the dialog shows it and
 * keeps Export disabled).
 */
export function animationRange(video: VideoModule, s: AnimationSettings): FrameRange | string {
  for (const [name, v] of [
    ['Width', s.width],
    ['Height', s.height],
  ] as const)
    if (!Number.isInteger(v) || v < 16 || v > MAX_VIDEO_SIDE)
      return `${name} must be a whole number in 16..${MAX_VIDEO_SIDE}.`;
  if (s.format !== 'zip') {
    const problem = video.videoSizeProblem(s.width, s.height);
    if (problem) return problem;
  }
  if (!Number.isInteger(s.samples) || s.samples < 1 || s.samples > 256)
    return 'Samples must be a whole number in 1..256.';
  return video.framesBetween(s.start, s.end, s.fps);
}

/**
 * Renders the animation offscreen (a canvas and renderer of their own, made by createExporter) and
 * returns the file. Frames come from renderAnimation, at fixed times, in tiles, so the page stays
 * responsive; `signal` cancels (rejects with an AbortError, nothing is returned).
 */
export async function exportAnimation(
  video: VideoModule,
  exporter: Exporter,
  job: OffscreenJob,
  settings: AnimationSettings & { range: FrameRange; codec: VideoCodec | null },
  progress: { signal: AbortSignal; onProgress(framesDone: number): void },
): Promise<Blob> {
  const { canvas, renderer } = exporter;
  const sink =
    settings.format === 'zip'
      ? pngZipSink(canvas, settings.range.count)
      : await video.createVideoSink(canvas, {
          format: settings.format,
          codec: settings.codec!,
          fps: settings.range.fps,
        });
  const bytes = await video.renderAnimation(
    renderer,
    { doc: job.doc, camera: job.camera, range: settings.range, samples: settings.samples },
    sink,
    progress,
  );
  const type = settings.format === 'zip' ? 'application/zip' : `video/${settings.format}`;
  return new Blob([bytes as Uint8Array<ArrayBuffer>], { type });
}

/**
 * Frames as PNGs (canvas.toBlob) in a zip, for browsers without a WebCodecs video encoder. PNGs are
 * compressed already, so the zip only stores them (level 0).
 */
function pngZipSink(canvas: HTMLCanvasElement, count: number): FrameSink {
  const files: Record<string, Uint8Array> = {};
  const digits = Math.max(4, String(count - 1).length);
  return {
    async add(index) {
      const blob = await new Promise<Blob | null>((resolve) => canvas.toBlob(resolve, 'image/png'));
      if (!blob) throw new Error('The browser could not encode a frame as PNG.');
      files[`frame-${String(index).padStart(digits, '0')}.png`] = new Uint8Array(await blob.arrayBuffer());
    },
    finish: async () => zipSync(files, { level: 0 }),
    async cancel() {
      for (const name of Object.keys(files)) delete files[name];
    },
  };
}
