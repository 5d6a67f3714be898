import { describe, expect, it } from 'vitest';
import {
  animationFrame,
  animationTime,
  applyAnimation,
  sampleTrack,
  smoothEase,
  type Animation,
  type AnimationTrack,
} from './animation.js';
import type { SceneDocument, Vec3 } from './types.js';

const fov = (keys: AnimationTrack['keys']): AnimationTrack => ({ target: { camera: 'fov' }, keys });

describe('sampleTrack', () => {
  const linear = fov([
    { t: 1, value: 30 },
    { t: 3, value: 50 },
    { t: 4, value: 20 },
  ]);

  it('interpolates linearly between keys', () => {
    expect(sampleTrack(linear, 1.5)).toBeCloseTo(35, 12);
    expect(sampleTrack(linear, 2)).toBeCloseTo(40, 12);
    expect(sampleTrack(linear, 3.25)).toBeCloseTo(42.5, 12);
  });

  it('hits each key exactly at its time', () => {
    expect(sampleTrack(linear, 1)).toBe(30);
    expect(sampleTrack(linear, 3)).toBe(50);
    expect(sampleTrack(linear, 4)).toBe(20);
  });

  it('holds the first value before the first key and the last after the last', () => {
    expect(sampleTrack(linear, 0)).toBe(30);
    expect(sampleTrack(linear, -5)).toBe(30);
    expect(sampleTrack(linear, 9)).toBe(20);
  });

  it('a single key holds its value at every time', () => {
    expect(sampleTrack(fov([{ t: 2, value: 60 }]), 0)).toBe(60);
    expect(sampleTrack(fov([{ t: 2, value: 60 }]), 7)).toBe(60);
  });

  it('eases a smooth segment with smoothstep 3u^2 - 2u^3', () => {
    const smooth = fov([
      { t: 0, value: 0, ease: 'smooth' },
      { t: 2, value: 100 },
    ]);
    // u = 0.25: 3 * 0.0625 - 2 * 0.015625 = 0.15625
    expect(sampleTrack(smooth, 0.5)).toBeCloseTo(15.625, 12);
    expect(sampleTrack(smooth, 1)).toBeCloseTo(50, 12);
    // u = 0.9: 3 * 0.81 - 2 * 0.729 = 0.972
    expect(sampleTrack(smooth, 1.8)).toBeCloseTo(97.2, 12);
    expect(smoothEase(0)).toBe(0);
    expect(smoothEase(1)).toBe(1);
  });

  it("takes each segment's ease from its earlier key", () => {
    const mixed = fov([
      { t: 0, value: 0, ease: 'linear' },
      { t: 1, value: 10, ease: 'smooth' },
      { t: 2, value: 20 },
    ]);
    expect(sampleTrack(mixed, 0.25)).toBeCloseTo(2.5, 12);
    expect(sampleTrack(mixed, 1.25)).toBeCloseTo(10 + 10 * 0.15625, 12);
  });

  it('interpolates vec3 and colour values per component', () => {
    const eye: AnimationTrack = {
      target: { camera: 'eye' },
      keys: [
        { t: 0, value: [0, 10, -4] },
        { t: 4, value: [8, 2, 4] },
      ],
    };
    expect(sampleTrack(eye, 1)).toEqual([2, 8, -2]);
    const tint: AnimationTrack = {
      target: { node: 'm', param: 'color' },
      keys: [
        { t: 0, value: [1, 0, 0], ease: 'smooth' },
        { t: 1, value: [0, 0, 1] },
      ],
    };
    const [r, g, b] = sampleTrack(tint, 0.25) as number[];
    expect(r).toBeCloseTo(0.84375, 12);
    expect(g).toBe(0);
    expect(b).toBeCloseTo(0.15625, 12);
  });

  it('finds the segment among many keys', () => {
    const keys = Array.from({ length: 1000 }, (_, i) => ({ t: i, value: i * i }));
    // Between 500 (250000) and 501 (251001): a quarter of the way.
    expect(sampleTrack(fov(keys), 500.25)).toBeCloseTo(250000 + 1001 / 4, 9);
  });
});

describe('animationTime', () => {
  const anim = (loop?: [number, number]): Animation => ({ duration: 4, ...(loop ? { loop } : {}), tracks: [] });

  it('wraps times past the loop end into the loop', () => {
    expect(animationTime(anim(), 1.5)).toBe(1.5);
    expect(animationTime(anim(), 4)).toBe(4);
    expect(animationTime(anim(), 5.5)).toBeCloseTo(1.5, 12);
    expect(animationTime(anim(), 9)).toBeCloseTo(1, 12);
  });

  it('plays the part before the loop once, then repeats the loop', () => {
    const a = anim([1, 3]);
    expect(animationTime(a, 0.5)).toBe(0.5);
    expect(animationTime(a, 2.5)).toBe(2.5);
    expect(animationTime(a, 3.5)).toBeCloseTo(1.5, 12);
    expect(animationTime(a, 6.25)).toBeCloseTo(2.25, 12);
  });

  it('shows 0 for negative and NaN times', () => {
    expect(animationTime(anim(), -2)).toBe(0);
    expect(animationTime(anim(), NaN)).toBe(0);
  });
});

describe('sampleTrack of a rounding (int) track', () => {
  const keys = (ease?: 'smooth') => [
    { t: 0, value: 2, ...(ease ? { ease } : {}) },
    { t: 4, value: 6 },
  ];
  const iterations = { node: 'm', param: 'iterations' };

  it('steps 2, 3, 4, 5, 6 at whole seconds over 4 s, and rounds between them', () => {
    const track = { target: iterations, keys: keys(), round: true };
    expect([0, 1, 2, 3, 4].map((t) => sampleTrack(track, t))).toEqual([2, 3, 4, 5, 6]);
    // 2.4 at 0.4 s rounds down, 2.6 at 0.6 s up; without round the value is the fraction.
    expect(sampleTrack(track, 0.4)).toBe(2);
    expect(sampleTrack(track, 0.6)).toBe(3);
    expect(sampleTrack({ target: iterations, keys: keys() }, 0.6)).toBeCloseTo(2.6, 12);
  });

  it('gives a whole number at every sampled time, linear and smooth, and rounds vec3 components', () => {
    for (const ease of [undefined, 'smooth'] as const) {
      const track = { target: iterations, keys: keys(ease), round: true };
      for (let i = 0; i <= 400; i++) expect(Number.isInteger(sampleTrack(track, i / 100 - 0.5))).toBe(true);
    }
    const eye = {
      target: { camera: 'eye' as const },
      keys: [
        { t: 0, value: [0, 0, 0] as Vec3 },
        { t: 1, value: [2, 4, -4] as Vec3 },
      ],
    };
    expect(sampleTrack({ ...eye, round: true }, 0.3)).toEqual([1, 1, -1]);
  });
});

describe('applyAnimation', () => {
  const doc = (): SceneDocument => ({
    format: 'sdfgraph',
    version: 2,
    nodes: [
      { id: 'ball', kind: 'sdf.sphere', params: { radius: 1 }, position: { x: 0, y: 0 } },
      { id: 'box', kind: 'sdf.box', params: { size: [1, 1, 1] }, position: { x: 0, y: 100 } },
      { id: 'out', kind: 'scene.output', params: {}, position: { x: 400, y: 0 } },
    ],
    edges: [],
    output: 'out',
    camera: { eye: [0, 2, 6], target: [0, 0, 0], fov: 45 },
    animation: {
      duration: 2,
      tracks: [
        {
          target: { node: 'ball', param: 'radius' },
          keys: [
            { t: 0, value: 1 },
            { t: 2, value: 3 },
          ],
        },
        {
          target: { camera: 'eye' },
          keys: [
            { t: 0, value: [0, 2, 6] },
            { t: 2, value: [6, 2, 0] },
          ],
        },
      ],
    },
  });

  it('writes the sampled values into params and the camera, leaving the input as it was', () => {
    const input = doc();
    const before = JSON.stringify(input);
    const at = applyAnimation(input, 0.5);
    expect(at.nodes[0].params.radius).toBeCloseTo(1.5, 12);
    expect(at.camera).toEqual({ eye: [1.5, 2, 4.5], target: [0, 0, 0], fov: 45 });
    expect(JSON.stringify(input)).toBe(before);
    // Nodes without tracks keep their objects (the editor's canvas and compile caches rely on it).
    expect(at.nodes[1]).toBe(input.nodes[1]);
  });

  it('wraps past the loop end unless told not to', () => {
    expect(applyAnimation(doc(), 2.5).nodes[0].params.radius).toBeCloseTo(1.5, 12);
    expect(applyAnimation(doc(), 2.5, { wrap: false }).nodes[0].params.radius).toBe(3);
  });

  it('returns the same document when nothing is animated', () => {
    const plain = { ...doc(), animation: undefined };
    expect(applyAnimation(plain, 1)).toBe(plain);
  });

  it('skips tracks whose node or param does not exist', () => {
    const d = doc();
    d.animation!.tracks.push({ target: { node: 'gone', param: 'radius' }, keys: [{ t: 0, value: 2 }] });
    d.animation!.tracks.push({ target: { node: 'box', param: 'nope' }, keys: [{ t: 0, value: 2 }] });
    const at = applyAnimation(d, 1);
    expect(at.nodes.map((n) => n.id)).toEqual(['ball', 'box', 'out']);
    expect(at.nodes[1].params).toEqual({ size: [1, 1, 1] });
  });
});

describe('animationFrame', () => {
  const base: SceneDocument = {
    format: 'sdfgraph',
    version: 2,
    nodes: [{ id: 'out', kind: 'scene.output', params: {}, position: { x: 0, y: 0 } }],
    edges: [],
    output: 'out',
  };
  it('gives Time nodes the looped time with an animation, the time itself without', () => {
    expect(animationFrame(base, 7.5).time).toBe(7.5);
    expect(animationFrame({ ...base, animation: { duration: 2, tracks: [] } }, 7.5).time).toBeCloseTo(1.5, 12);
  });
});
