import type { RaymarchRenderer } from '../RaymarchRenderer.js';

/**
 * The headless page's frame-budget protection. The editor never draws a frame of unknown cost at
 * full size: it times small probe frames first (RaymarchRenderer.probe). A headless render must come
 * out at its exact size, so instead it times the same kind of probes, predicts the whole render and
 * refuses one that cannot fit its time limit before drawing a single full frame.
 */

/** One timed probe frame at `scale` of the full width and height. */
export interface Probe {
  scale: number;
  ms: number;
}

/** The first probe's scale (1/4096 of the pixels), the editor's guard scale; probes grow to 1/4. */
const FIRST_PROBE_SCALE = 1 / 64;
const LAST_PROBE_SCALE = 1 / 4;

/** A probe is drawn only while it is predicted to take at most this share of the time limit. */
const PROBE_SHARE = 1 / 20;

/**
 * A full-size frame's predicted time from probes at growing scales, with the model the editor's
 * adaptive resolution fits (adaptive.ts): time = fixed + perArea * scale^2, the last two probes
 * separating the two (one probe alone counts all of its time as per pixel, which can only overstate).
 */
export function predictFrameMs(probes: readonly Probe[]): number {
  const last = probes[probes.length - 1];
  const prev = probes.length > 1 ? probes[probes.length - 2] : null;
  if (!prev) return last.ms / last.scale ** 2;
  const perArea = Math.max(0, (last.ms - prev.ms) / (last.scale ** 2 - prev.scale ** 2));
  const fixed = Math.max(0, last.ms - perArea * last.scale ** 2);
  return fixed + perArea;
}

/** Draws one frame at `scale` of `width` x `height` and waits for it (a one-pixel read). */
function timeFrame(r: RaymarchRenderer, width: number, height: number, scale: number): number {
  r.setSize(Math.max(1, Math.round(width * scale)), Math.max(1, Math.round(height * scale)));
  r.setCamera({}); // a fresh frame, never one skipped as already converged
  const t = performance.now();
  r.render();
  waitForFrame(r);
  return Math.max(0.01, performance.now() - t);
}

/** Blocks until the GPU has drawn what was submitted: reading a pixel must wait for it. */
function waitForFrame(r: RaymarchRenderer): void {
  const gl = r.gl;
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
}

/**
 * Times probe frames of the current scene and options, from FIRST_PROBE_SCALE up by factors of 4 in
 * area while a probe fits PROBE_SHARE of `limitMs`, and predicts a full-size frame. Leaves the
 * renderer at `width` x `height`, with the next frame drawn afresh (so the picture is unchanged).
 */
function predictFullFrameMs(
  r: RaymarchRenderer,
  width: number,
  height: number,
  limitMs: number,
): { frameMs: number; probeScale: number } {
  // The first draw may include the driver compiling the program: the quicker of two is the truer.
  const first = Math.min(
    timeFrame(r, width, height, FIRST_PROBE_SCALE),
    timeFrame(r, width, height, FIRST_PROBE_SCALE),
  );
  const probes: Probe[] = [{ scale: FIRST_PROBE_SCALE, ms: first }];
  for (let scale = FIRST_PROBE_SCALE * 2; scale <= LAST_PROBE_SCALE; scale *= 2) {
    if (predictFrameMs(probes) * scale ** 2 > limitMs * PROBE_SHARE) break;
    probes.push({ scale, ms: timeFrame(r, width, height, scale) });
  }
  r.setSize(width, height);
  r.setCamera({});
  return { frameMs: predictFrameMs(probes), probeScale: probes[probes.length - 1].scale };
}

/** A duration for a message: 2.5 s, 48 s, 12 min, 40 h. */
function duration(ms: number): string {
  const s = ms / 1000;
  if (s < 10) return `${s.toFixed(1)} s`;
  if (s < 600) return `${Math.round(s)} s`;
  return s < 36000 ? `${Math.round(s / 60)} min` : `${Math.round(s / 3600)} h`;
}

/**
 * Draws `samples` frames of the current scene at `width` x `height` within `limitMs`, or returns
 * why not: refused before any full-size frame when probes predict more than twice the limit (a
 * prediction, so with room for error), stopped between frames once the limit is used up. A single
 * frame past the limit cannot be interrupted from here: the caller's own timeout ends it.
 */
export function drawWithinLimit(
  r: RaymarchRenderer,
  samples: number,
  limitMs: number,
  [width, height]: [number, number],
): string | null {
  const t0 = performance.now();
  const { frameMs, probeScale } = predictFullFrameMs(r, width, height, limitMs);
  const left = limitMs - (performance.now() - t0);
  if (frameMs * samples > 2 * left) {
    return (
      `this render would take about ${duration(frameMs * samples)} (${samples} frame${samples === 1 ? '' : 's'} of ` +
      `about ${duration(frameMs)}, timed on frames at 1/${Math.round(1 / probeScale)} of the width and height), ` +
      `and ${duration(left)} of its time limit are left`
    );
  }
  for (let i = 0; i < samples; i++) {
    r.render();
    waitForFrame(r);
    const used = performance.now() - t0;
    if (used > limitMs && i + 1 < samples)
      return `the time limit of ${duration(limitMs)} ran out after ${i + 1} of ${samples} frames`;
  }
  return null;
}
