import { ALL_FORMATS, BufferSource, EncodedPacketSink, Input } from 'mediabunny';
import { luma, type Image } from './renderHarness';

/** What a video file holds, read back by mediabunny's demuxer (Node: no decoding needed). */
export interface VideoFacts {
  mimeType: string;
  codec: string | null;
  width: number;
  height: number;
  /** Seconds, from the container's packets (end of the last frame). */
  duration: number;
  /** Encoded frames, in decode order. */
  frames: number;
  /** Presentation times of the frames in seconds, sorted. */
  timestamps: number[];
}

/** Demuxes a WebM or MP4 file: its codec, size, duration and every frame's timestamp. */
export async function videoFacts(bytes: Uint8Array): Promise<VideoFacts> {
  const input = new Input({ source: new BufferSource(bytes), formats: ALL_FORMATS });
  const track = await input.getPrimaryVideoTrack();
  if (!track) throw new Error('the file has no video track');
  const timestamps: number[] = [];
  for await (const packet of new EncodedPacketSink(track).packets()) timestamps.push(packet.timestamp);
  timestamps.sort((a, b) => a - b);
  return {
    mimeType: await input.getMimeType(),
    codec: track.codec,
    width: track.displayWidth,
    height: track.displayHeight,
    duration: await input.computeDuration(),
    frames: timestamps.length,
    timestamps,
  };
}

/**
 * The mean x (0..1 of the width) of the pixels that differ from the top-left corner's colour by more
 * than `threshold` in luma: where a bright object stands against a flat background.
 */
export function objectCentreX(img: Image, threshold = 25): number {
  const bg = luma(img, 0, 0);
  let sum = 0;
  let n = 0;
  for (let y = 0; y < img.height; y++)
    for (let x = 0; x < img.width; x++)
      if (Math.abs(luma(img, x, y) - bg) > threshold) {
        sum += x;
        n++;
      }
  return n === 0 ? NaN : sum / n / img.width;
}
