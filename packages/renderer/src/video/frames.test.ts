import { describe, expect, it } from 'vitest';
import type { SceneDocument } from '@sdfgraph/graph';
import { DEFAULT_CAMERA } from '../camera.js';
import { frameTime, framesBetween, sceneAt } from './frames.js';

const doc = (animation?: SceneDocument['animation']): SceneDocument => ({
  format: 'sdfgraph',
  version: 2,
  nodes: [
    { id: 'ball', kind: 'sdf.sphere', params: { radius: 0.5 }, position: { x: 0, y: 0 } },
    { id: 'out', kind: 'scene.output', params: {}, position: { x: 200, y: 0 } },
  ],
  edges: [{ from: { node: 'ball', port: 'out' }, to: { node: 'out', port: 'shape' } }],
  output: 'out',
  ...(animation ? { animation } : {}),
});

describe('framesBetween', () => {
  it('covers [start, end) at fps: 2 s at 24 fps is 48 frames, frame i at start + i / fps', () => {
    const r = framesBetween(0.5, 2.5, 24);
    expect(r).toEqual({ start: 0.5, fps: 24, count: 48 });
    if (typeof r === 'string') throw new Error(r);
    expect(frameTime(r, 0)).toBe(0.5);
    expect(frameTime(r, 47)).toBeCloseTo(0.5 + 47 / 24, 12);
  });
  it('rounds to whole frames, so decimal times that binary floats miss by a hair still count', () => {
    expect(framesBetween(0.1, 0.4, 10)).toEqual({ start: 0.1, fps: 10, count: 3 });
  });
  it('names what is wrong', () => {
    expect(framesBetween(-1, 2, 24)).toBe('Start must be a time of 0 seconds or more (got -1).');
    expect(framesBetween(2, 2, 24)).toBe('End must be after start (2 s; got 2).');
    expect(framesBetween(0, 2, 0)).toBe('Frames per second must be in 1..240 (got 0).');
    expect(framesBetween(0, 3600, 30)).toBe('That is 108000 frames; an export renders at most 36000.');
  });
});

describe('sceneAt', () => {
  it('without an animation: the document itself, the Time node at t, the view as given', () => {
    const d = doc();
    expect(sceneAt(d, 1.25, DEFAULT_CAMERA)).toEqual({ doc: d, time: 1.25, camera: DEFAULT_CAMERA });
    expect(sceneAt(d, 1.25, DEFAULT_CAMERA).doc).toBe(d);
  });
  it('writes keyframed params and camera channels; the view keeps its other channels; time loops', () => {
    const d = doc({
      duration: 2,
      tracks: [
        {
          target: { node: 'ball', param: 'radius' },
          keys: [
            { t: 0, value: 0.5 },
            { t: 2, value: 1.5 },
          ],
        },
        {
          target: { camera: 'fov' },
          keys: [
            { t: 0, value: 30 },
            { t: 2, value: 70 },
          ],
        },
      ],
    });
    const view = { eye: [1, 2, 3], target: [0, 1, 0], up: [0, 1, 0], fov: 45 } as typeof DEFAULT_CAMERA;
    const at = sceneAt(d, 0.5, view);
    expect(at.doc.nodes[0].params.radius).toBeCloseTo(0.75, 12);
    expect(at.time).toBe(0.5);
    expect(at.camera).toEqual({ ...view, fov: 40 });
    // Past the end the animation (loop = the whole of it) comes round: 2.5 s shows 0.5 s.
    const wrapped = sceneAt(d, 2.5, view);
    expect(wrapped.time).toBeCloseTo(0.5, 12);
    expect(wrapped.doc.nodes[0].params.radius).toBeCloseTo(0.75, 12);
    // The input is not changed.
    expect(d.nodes[0].params.radius).toBe(0.5);
    expect(d.camera).toBeUndefined();
  });
});
