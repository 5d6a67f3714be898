import {
  BufferTarget,
  CanvasSource,
  getFirstEncodableVideoCodec,
  Mp4OutputFormat,
  Output,
  QUALITY_HIGH,
  WebMOutputFormat,
  type VideoCodec,
} from 'mediabunny';

/** The video containers an animation exports to. */
export type VideoFormat = 'webm' | 'mp4';

/** Codecs tried for each container, best first (VP9 then VP8 in WebM; H.264 in MP4, where the browser has it). */
export const VIDEO_CODECS: Record<VideoFormat, VideoCodec[]> = {
  webm: ['vp9', 'vp8'],
  mp4: ['avc'],
};

/** Where a finished export's frames go: one call per frame, in order, then finish or cancel. */
export interface FrameSink {
  /** Takes frame `index` (shown for 1 / fps seconds) from the canvas it renders to; resolves when it can take the next. */
  add(index: number): Promise<void>;
  /** The finished file. */
  finish(): Promise<Uint8Array>;
  /** Drops everything (no file). */
  cancel(): Promise<void>;
}

/**
 * The codec this browser can encode `format` with at this size, or null: WebCodecs may be missing
 * (an insecure page, an old browser) or lack the codec (H.264 in some Linux builds).
 */
export async function videoCodecFor(
  format: VideoFormat,
  size: { width: number; height: number; fps: number },
): Promise<VideoCodec | null> {
  if (typeof VideoEncoder === 'undefined') return null;
  try {
    return await getFirstEncodableVideoCodec(VIDEO_CODECS[format], {
      width: size.width,
      height: size.height,
      frameRate: size.fps,
    });
  } catch {
    return null;
  }
}

/** The sizes a video export accepts: 4:2:0 chroma halves each side, so both must be even. */
export function videoSizeProblem(width: number, height: number): string | null {
  if (width % 2 || height % 2) return `A video's width and height must be even (got ${width}×${height}).`;
  return null;
}

/**
 * A sink that encodes the canvas's frames with WebCodecs (mediabunny's CanvasSource) and muxes them
 * into one WebM or MP4 file in memory. Frame i gets timestamp i / fps and duration 1 / fps, so the
 * file's duration is frames / fps however long each took to render.
 */
export async function createVideoSink(
  canvas: HTMLCanvasElement | OffscreenCanvas,
  opts: { format: VideoFormat; codec: VideoCodec; fps: number },
): Promise<FrameSink> {
  const target = new BufferTarget();
  const output = new Output({
    format: opts.format === 'webm' ? new WebMOutputFormat() : new Mp4OutputFormat({ fastStart: 'in-memory' }),
    target,
  });
  const source = new CanvasSource(canvas, { codec: opts.codec, quality: QUALITY_HIGH, keyFrameInterval: 1 });
  output.addVideoTrack(source, { frameRate: opts.fps });
  await output.start();
  return {
    add: (index) => source.add(index / opts.fps, 1 / opts.fps),
    async finish() {
      await output.finalize();
      return new Uint8Array(target.buffer!);
    },
    async cancel() {
      if (output.state !== 'finalized' && output.state !== 'canceled') await output.cancel();
    },
  };
}
