import { applyAnimation, type SceneDocument } from '@sdfgraph/graph';
import type { StoreApi } from 'zustand/vanilla';
import type { DocumentStore } from '../store/documentStore';
import type { Playback } from '../store/playback';

/** The part of the renderer the animator drives: uniforms, the view and the Time nodes' time. */
export interface AnimationSink {
  updateParams(doc: SceneDocument): void;
  setCamera(camera: { eye?: [number, number, number]; target?: [number, number, number]; fov?: number }): void;
  setTime(t: number): void;
  /** Stops the renderer's own clock (the viewport's Play for Time nodes): the timeline's playhead rules. */
  pause(): void;
}

export interface Animator {
  /** `doc` as it looks at the playhead (the document itself when nothing is animated). */
  frameOf(doc: SceneDocument): SceneDocument;
  dispose(): void;
}

const hasCameraTracks = (doc: SceneDocument) => !!doc.animation?.tracks.some((t) => 'camera' in t.target);

/**
 * Plays the timeline: while playing, each animation frame advances the playhead by the time since the
 * last (requestAnimationFrame), and every playhead move (play or scrub) samples the keyframes in
 * TypeScript into the renderer's uniforms, camera and time. Values only: playing never recompiles.
 */
export function createAnimator(
  docs: DocumentStore,
  playback: Playback,
  sink: StoreApi<{ renderer: AnimationSink | null }>,
  frames: { request(cb: (now: number) => void): number; cancel(id: number): void } = {
    request: (cb) => requestAnimationFrame(cb),
    cancel: (id) => cancelAnimationFrame(id),
  },
): Animator {
  const frameOf = (doc: SceneDocument) => applyAnimation(doc, playback.getState().time, { wrap: false });

  /** Shows the document at the playhead; Time nodes follow it even in a scene without keys. */
  const push = (moveCamera: boolean) => {
    const r = sink.getState().renderer;
    if (!r) return;
    r.setTime(playback.getState().time);
    const doc = docs.getState().doc;
    if (!doc.animation) return;
    const frame = frameOf(doc);
    r.updateParams(frame);
    if (moveCamera && hasCameraTracks(doc) && frame.camera) r.setCamera(frame.camera);
  };

  let pending: number | null = null;
  let last: number | null = null;
  const tick = (now: number) => {
    pending = null;
    if (!playback.getState().playing) return;
    if (last !== null) playback.getState().advance((now - last) / 1000, docs.getState().doc.animation);
    last = now;
    pending = frames.request(tick);
  };

  const offPlayback = playback.subscribe((s, prev) => {
    if (s.playing && !prev.playing) {
      sink.getState().renderer?.pause();
      last = null;
      pending = frames.request(tick);
    } else if (!s.playing && pending !== null) {
      frames.cancel(pending);
      pending = null;
    }
    if (s.time !== prev.time) push(true);
  });
  // A key added or moved shows at once; the camera only when a camera track changed, so orbiting is kept.
  const offDocs = docs.subscribe((s, prev) => {
    if (s.doc.animation !== prev.doc.animation) push(hasCameraTracks(s.doc) || hasCameraTracks(prev.doc));
  });

  return {
    frameOf,
    dispose() {
      if (pending !== null) frames.cancel(pending);
      offPlayback();
      offDocs();
    },
  };
}
