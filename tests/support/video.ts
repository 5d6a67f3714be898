import { join } from 'node:path';
import type { BrowserContext } from '@playwright/test';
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
 * The mean position (0..1 of the width and of the height, y from the top) of the pixels whose luma
 * differs from the top-left corner's by more than `threshold`: where an object stands against a flat
 * background. NaN when there is none.
 */
export function objectCentre(img: Image, threshold = 25): { x: number; y: number } {
  const bg = luma(img, 0, 0);
  let sx = 0;
  let sy = 0;
  let n = 0;
  for (let y = 0; y < img.height; y++)
    for (let x = 0; x < img.width; x++)
      if (Math.abs(luma(img, x, y) - bg) > threshold) {
        sx += x;
        sy += y;
        n++;
      }
  return { x: sx / n / img.width, y: sy / n / img.height };
}

/**
 * Decodes the frames of a video shown at `times` (seconds) with WebCodecs, in a blank page of the
 * context at `origin` (WebCodecs needs a secure origin such as http://127.0.0.1; the page is answered
 * by page.route, so it loads nothing else), and returns their RGBA pixels.
 */
export async function decodeFrames(
  context: BrowserContext,
  origin: string,
  bytes: Uint8Array,
  times: number[],
): Promise<Image[]> {
  const page = await context.newPage();
  try {
    const url = `${origin}/__sdfgraph-decode.html`;
    await page.route(url, (route) =>
      route.fulfill({ contentType: 'text/html', body: '<!doctype html><title>decode</title>' }),
    );
    await page.goto(url);
    await page.addScriptTag({ path: join(process.cwd(), 'node_modules/mediabunny/dist/bundles/mediabunny.min.cjs') });
    const frames = await page.evaluate(
      async ({ b64, times }) => {
        const M = (globalThis as unknown as { Mediabunny: typeof import('mediabunny') }).Mediabunny;
        const data = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
        const input = new M.Input({ source: new M.BufferSource(data), formats: M.ALL_FORMATS });
        const track = (await input.getPrimaryVideoTrack())!;
        const sink = new M.CanvasSink(track, { poolSize: 0 });
        const out: { width: number; height: number; rgba: number[] }[] = [];
        for (const t of times) {
          const frame = (await sink.getCanvas(t))!;
          const { width, height } = frame.canvas;
          const copy = new OffscreenCanvas(width, height);
          const ctx = copy.getContext('2d')!;
          ctx.drawImage(frame.canvas, 0, 0);
          out.push({ width, height, rgba: [...ctx.getImageData(0, 0, width, height).data] });
        }
        return out;
      },
      { b64: Buffer.from(bytes).toString('base64'), times },
    );
    return frames.map((f) => ({ width: f.width, height: f.height, data: new Uint8Array(f.rgba) }));
  } finally {
    await page.close();
  }
}
