import { describe, expect, it } from 'vitest';
import { animationFrame } from './animation.js';
import { parseDocument } from './format.js';
import { testCatalog } from './testing.js';
import type { Catalog } from './signature.js';
import type { SceneDocument } from './types.js';
import { validateGraph } from './validate.js';

const catalog: Catalog = new Map([
  ...testCatalog(),
  [
    'mat.tint',
    {
      id: 'mat.tint',
      title: 'Tint',
      category: 'materials',
      inputs: [{ name: 'shape', type: 'sdf' }],
      output: 'sdf',
      params: [{ name: 'color', type: 'color', default: [1, 1, 1] }],
    },
  ],
]);

const doc = (animation: unknown, camera = true): SceneDocument =>
  ({
    format: 'sdfgraph',
    version: 2,
    nodes: [
      { id: 's', kind: 'sdf.sphere', params: { radius: 1 }, position: { x: 0, y: 0 } },
      { id: 'm', kind: 'fractal.menger', params: { iterations: 4, mode: 'a', flag: false }, position: { x: 0, y: 0 } },
      { id: 'tint', kind: 'mat.tint', params: { color: [1, 1, 1] }, position: { x: 0, y: 0 } },
      { id: 'out', kind: 'scene.output', params: {}, position: { x: 400, y: 0 } },
    ],
    edges: [
      { from: { node: 's', port: 'out' }, to: { node: 'tint', port: 'shape' } },
      { from: { node: 'tint', port: 'out' }, to: { node: 'out', port: 'shape' } },
    ],
    output: 'out',
    ...(camera ? { camera: { eye: [0, 2, 6], target: [0, 0, 0] } } : {}),
    animation,
  }) as SceneDocument;

const problems = (input: unknown) => {
  const r = validateGraph(input, catalog);
  return r.ok ? [] : r.errors.map((e) => `${e.path}: ${e.message}`);
};

const track = (target: unknown, keys: unknown[]) => ({ target, keys });

describe('checkAnimation (through validateGraph)', () => {
  it('accepts float, colour and camera tracks', () => {
    const anim = {
      duration: 4,
      loop: [1, 3],
      tracks: [
        track({ node: 's', param: 'radius' }, [
          { t: 0, value: 1, ease: 'smooth' },
          { t: 4, value: 2 },
        ]),
        track({ node: 'tint', param: 'color' }, [{ t: 1, value: [0, 0.5, 1] }]),
        track({ camera: 'eye' }, [{ t: 0, value: [1, 2, 3] }]),
        track({ camera: 'fov' }, [{ t: 2, value: 60 }]),
      ],
    };
    expect(problems(doc(anim))).toEqual([]);
  });

  it('names a track on a missing node, a missing param and a non-animatable param', () => {
    const anim = {
      duration: 4,
      tracks: [
        track({ node: 'ghost', param: 'radius' }, [{ t: 0, value: 1 }]),
        track({ node: 's', param: 'size' }, [{ t: 0, value: 1 }]),
        track({ node: 'm', param: 'mode' }, [{ t: 0, value: 3 }]),
      ],
    };
    expect(problems(doc(anim))).toEqual([
      'animation.tracks[0].target.node: Track animates node "ghost", which does not exist.',
      'animation.tracks[1].target.param: Track animates param "size" of node "s" (Sphere), which has no such param.',
      'animation.tracks[2].target.param: Track animates param "mode" of node "m" (Menger Sponge), an enum param; ' +
        'only float, int, vec3 and colour params can be animated.',
    ]);
  });

  it('accepts a rounding int track of whole keys within min/max, and names a fractional, out-of-range or unrounded one', () => {
    const keys = [
      { t: 0, value: 2 },
      { t: 4, value: 6 },
    ];
    const iterations = { node: 'm', param: 'iterations' };
    expect(problems(doc({ duration: 4, tracks: [{ ...track(iterations, keys), round: true }] }))).toEqual([]);
    const bad = [
      { t: 0, value: 2.5 },
      { t: 2, value: 9 },
      { t: 4, value: [1, 2, 3] },
    ];
    expect(problems(doc({ duration: 4, tracks: [{ ...track(iterations, bad), round: true }] }))).toEqual([
      'animation.tracks[0].keys[0].value: Key 0 of param "iterations" of node "m" (Menger Sponge): the value must be a whole number.',
      'animation.tracks[0].keys[1].value: Key 1 of param "iterations" of node "m" (Menger Sponge): the value must be between 0 and 8 (got 9).',
      'animation.tracks[0].keys[2].value: Key 2 of param "iterations" of node "m" (Menger Sponge): the value must be a number.',
    ]);
    // Every frame's document is valid: the int param holds a whole number at each sampled time.
    const animated = doc({ duration: 4, tracks: [{ ...track(iterations, keys), round: true }] });
    for (let i = 0; i <= 40; i++) {
      const frame = animationFrame(animated, i / 10).doc;
      expect(validateGraph(frame, catalog).ok).toBe(true);
      expect(frame.nodes[1].params.iterations).toBe(Math.round(2 + i / 10));
    }
    expect(problems(doc({ duration: 4, tracks: [track(iterations, keys)] }))).toEqual([
      'animation.tracks[0]: Track animates param "iterations" of node "m" (Menger Sponge), an int param: ' +
        'give the track "round": true so that its values between keys are whole numbers.',
    ]);
  });

  it('names keys out of order and outside the duration', () => {
    const anim = {
      duration: 2,
      tracks: [
        track({ node: 's', param: 'radius' }, [
          { t: 0, value: 1 },
          { t: 1.5, value: 2 },
          { t: 1, value: 3 },
          { t: 2.5, value: 3 },
        ]),
      ],
    };
    expect(problems(doc(anim))).toEqual([
      'animation.tracks[0].keys[2].t: Key 2 of param "radius" of node "s" (Sphere) is at 1 s, not after key 1 at 1.5 s: ' +
        'keys must be in increasing time.',
      'animation.tracks[0].keys[3].t: Key 3 of param "radius" of node "s" (Sphere) is at 2.5 s, outside the animation (0 to 2 s).',
    ]);
  });

  it('names values of the wrong type or out of range', () => {
    const anim = {
      duration: 2,
      tracks: [
        track({ node: 's', param: 'radius' }, [
          { t: 0, value: [1, 2, 3] },
          { t: 1, value: 500 },
        ]),
        track({ node: 'tint', param: 'color' }, [
          { t: 0, value: 0.5 },
          { t: 1, value: [0, 2, 0] },
        ]),
        track({ camera: 'fov' }, [{ t: 0, value: 150 }]),
      ],
    };
    expect(problems(doc(anim))).toEqual([
      'animation.tracks[0].keys[0].value: Key 0 of param "radius" of node "s" (Sphere): the value must be a number.',
      'animation.tracks[0].keys[1].value: Key 1 of param "radius" of node "s" (Sphere): the value must be between 0.001 and 100 (got 500).',
      'animation.tracks[1].keys[0].value: Key 0 of param "color" of node "tint" (Tint): the value must be a list of three numbers.',
      'animation.tracks[1].keys[1].value: Key 1 of param "color" of node "tint" (Tint): ' +
        'the value must have every component between 0 and 1.',
      "animation.tracks[2].keys[0].value: Key 0 of the camera's fov: the value must be between 10 and 120 degrees.",
    ]);
  });

  it('refuses a bad loop, a second track on one target and camera tracks without a camera', () => {
    const anim = {
      duration: 2,
      loop: [1.5, 3],
      tracks: [
        track({ node: 's', param: 'radius' }, [{ t: 0, value: 1 }]),
        track({ node: 's', param: 'radius' }, [{ t: 1, value: 2 }]),
        track({ camera: 'target' }, [{ t: 0, value: [0, 0, 0] }]),
      ],
    };
    expect(problems(doc(anim, false))).toEqual([
      "animation.loop: The animation's loop [1.5, 3] must have its start before its end, both from 0 to the duration 2.",
      'animation.tracks[1].target: Track 1 animates param "radius" of node "s" (Sphere), as track 0 does.',
      `animation.tracks[2].target: Track animates the camera's target, but the scene has no "camera" block to start from.`,
    ]);
  });

  it('gives structural problems their paths', () => {
    const anim = {
      duration: 0,
      tracks: [track({ light: 1 }, []), track({ camera: 'fov' }, [{ t: 0, value: 1, ease: 'bounce' }])],
    };
    expect(problems(doc(anim))).toEqual(
      [
        'animation.duration must be more than 0 and at most 3600 seconds.',
        'animation.tracks[0].target must be { "node": "<node id>", "param": "<param name>" } or { "camera": "eye" | "target" | "fov" }.',
        'animation.tracks[0].keys must hold at least one key.',
        'animation.tracks[1].keys[0].ease must be "linear" or "smooth".',
      ].map((m) => `${m.split(' ')[0]}: ${m}`),
    );
  });

  it('checks 20000 keys quickly and lists at most 200 problems for a broken track', () => {
    const keys = Array.from({ length: 20000 }, (_, i) => ({ t: i / 10000, value: 1 + i / 20000 }));
    const start = performance.now();
    expect(problems(doc({ duration: 2, tracks: [track({ node: 's', param: 'radius' }, keys)] }))).toEqual([]);
    const backwards = keys.map((k, i) => ({ ...k, t: 2 - i / 10000 }));
    const listed = problems(doc({ duration: 2, tracks: [track({ node: 's', param: 'radius' }, backwards)] }));
    expect(listed.length).toBe(200);
    expect(listed[0]).toBe(
      'animation.tracks[0].keys[1].t: Key 1 of param "radius" of node "s" (Sphere) is at 1.9999 s, not after key 0 at 2 s: ' +
        'keys must be in increasing time.',
    );
    // A bound for an accidental quadratic walk, generous for a loaded machine.
    expect(performance.now() - start).toBeLessThan(3000);
  });

  it('survives a save and open', () => {
    const anim = {
      duration: 3,
      tracks: [track({ node: 's', param: 'radius' }, [{ t: 0.5, value: 1.25, ease: 'smooth' }])],
    };
    const r = parseDocument(JSON.stringify(doc(anim)), catalog);
    expect(r.ok && r.value.animation).toEqual(anim);
  });
});
