import { describe, expect, it } from 'vitest';
import { createStore } from 'zustand/vanilla';
import { CATALOG, compileGraph } from '@sdfgraph/compiler';
import type { SceneDocument } from '@sdfgraph/graph';
import { createDocumentStore } from '../store/documentStore';
import { createLiveView } from './liveView';
import { createAnimator, type AnimationSink } from './animator';
import { advanceTime, createPlayback } from '../store/playback';

const scene = (): SceneDocument => ({
  format: 'sdfgraph',
  version: 2,
  nodes: [
    { id: 'ball', kind: 'sdf.sphere', params: { radius: 0.5 }, position: { x: 0, y: 0 } },
    { id: 'out', kind: 'scene.output', params: {}, position: { x: 200, y: 0 } },
  ],
  edges: [{ from: { node: 'ball', port: 'out' }, to: { node: 'out', port: 'shape' } }],
  output: 'out',
  camera: { eye: [0, 0, 4], target: [0, 0, 0] },
  animation: {
    duration: 2,
    tracks: [
      {
        target: { node: 'ball', param: 'radius' },
        keys: [
          { t: 0, value: 1 },
          { t: 2, value: 2 },
        ],
      },
      {
        target: { camera: 'fov' },
        keys: [
          { t: 0, value: 30 },
          { t: 2, value: 50, ease: 'smooth' },
        ],
      },
    ],
  },
});

/** A renderer stand-in that records what it was given, and frames driven by hand. */
function rig() {
  const radii: number[] = [];
  const calls: string[] = [];
  const renderer: AnimationSink = {
    updateParams: (doc) => radii.push(doc.nodes[0].params.radius as number),
    setCamera: (c) => calls.push(`camera fov ${c.fov}`),
    setTime: (t) => calls.push(`time ${t}`),
    pause: () => calls.push('pause'),
  };
  const queue: ((now: number) => void)[] = [];
  const frames = { request: (cb: (now: number) => void) => queue.push(cb), cancel: () => {} };
  const step = (now: number) => queue.splice(0).forEach((cb) => cb(now));
  const docs = createDocumentStore(scene(), CATALOG);
  const playback = createPlayback();
  const animator = createAnimator(
    docs,
    playback,
    createStore(() => ({ renderer })),
    frames,
  );
  return { docs, playback, animator, radii, calls, step };
}

describe('timeline animator', () => {
  it('plays by the frame clock: uniforms, camera and time follow the playhead, and nothing compiles', () => {
    const { docs, playback, animator, radii, calls, step } = rig();
    let compiles = 0;
    const live = createLiveView(docs, { setScene: () => compiles++, updateParams: () => {} }, (doc, o) =>
      compileGraph(animator.frameOf(doc), o),
    );
    live.compileNow();
    playback.getState().play();
    expect(calls).toEqual(['pause']);
    step(1000); // the first frame only starts the clock
    step(1500);
    step(2000);
    expect(playback.getState().time).toBeCloseTo(1, 12);
    expect(radii).toEqual([1.25, 1.5]);
    // fov at 1 s: 30 + 20 * smoothstep(0.5) = 40.
    expect(calls.slice(-2)).toEqual(['time 1', 'camera fov 40']);
    expect(calls.filter((c) => c.startsWith('time'))).toEqual(['time 0.5', 'time 1']);
    step(3500); // 2.5 s wraps round the loop [0, 2] to 0.5 s
    expect(playback.getState().time).toBeCloseTo(0.5, 12);
    playback.getState().pause();
    step(4000);
    expect(playback.getState().time).toBeCloseTo(0.5, 12);
    expect(compiles).toBe(1);
    live.dispose();
    animator.dispose();
  });

  it('a scrub shows the values at once; the live view uploads the document at the playhead', () => {
    const { docs, playback, animator, radii } = rig();
    playback.getState().seek(0.5, docs.getState().doc.animation);
    expect(radii).toEqual([1.25]);
    expect(animator.frameOf(docs.getState().doc).nodes[0].params.radius).toBe(1.25);
    // A scrub past the loop's end shows the time itself, not the wrapped one (only playing wraps).
    playback.getState().seek(5, docs.getState().doc.animation);
    expect(playback.getState().time).toBe(2);
  });

  it('Time nodes follow the playhead in a scene without keys; no uniforms are uploaded for it', () => {
    const { docs, playback, radii, calls } = rig();
    docs.getState().setAnimation(undefined);
    playback.getState().seek(3.25, undefined);
    expect(calls).toEqual(['time 0', 'time 3.25']);
    expect(radii).toEqual([]);
  });

  it('advanceTime wraps at the loop end and starts again at the loop start', () => {
    const anim = { duration: 4, loop: [1, 3] as [number, number], tracks: [] };
    expect(advanceTime(0.5, 0.25, anim)).toBe(0.75);
    expect(advanceTime(2.75, 0.5, anim)).toBeCloseTo(1.25, 12);
    expect(advanceTime(3.9, 0.5, undefined)).toBeCloseTo(0.4, 12);
  });
});
