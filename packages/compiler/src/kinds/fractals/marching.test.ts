import type { Vec3 } from '@sdfgraph/graph';
import { describe, expect, it } from 'vitest';
import type { KindDef } from '../types.js';
import { fractalKinds } from './index.js';

type Args = Record<string, number | Vec3>;
interface Prim {
  id: string;
  params: KindDef['params'];
  cpu: (p: Vec3, a: Args) => number;
  bounds: (a: Args) => { center: Vec3; radius: number };
  lipschitz: (a: Args) => number;
}

const kind = (id: string): Prim => fractalKinds.find((k) => k.id === id) as unknown as Prim;
const args = (k: Prim, over: Args = {}): Args => ({
  ...Object.fromEntries(
    k.params.map((s) => [
      s.name,
      s.type === 'enum' ? s.options.indexOf(s.default) : s.type === 'bool' ? +s.default : s.default,
    ]),
  ),
  ...over,
});
const rng = (seed: number) => () => (seed = (seed * 16807) % 2147483647) / 2147483647;

/** Param sets whose declared Lipschitz factor the march is checked with (the estimates are empirical). */
const MARCHED: [string, Args][] = [
  ['fractal.menger', {}],
  ['fractal.sierpinski', {}],
  ['fractal.mandelbulb', {}],
  ['fractal.mandelbulb', { power: 16, iterations: 12, bailout: 12 }],
  ['fractal.mandelbox', { iterations: 4 }],
  ['fractal.mandelbox', { scale: -1.5, iterations: 16 }],
  ['fractal.julia', {}],
  ['fractal.julia', { c: [-0.291, -0.399, 0.339], cw: 0.437, iterations: 16 }],
  ['fractal.kifs', { fold: 1, scale: 2, rotation: [20, 10, 5] }],
  ['fractal.torusKnot', {}],
  ['fractal.torusKnot', { p: 3, q: 5, amplitude: 0.05, frequency: 20 }],
  ['fractal.torusKnot', { p: 1, q: 6, amplitude: 0 }],
  ['fractal.uShape', {}],
];

describe('fractal kinds: sphere tracing with the declared Lipschitz factor', () => {
  for (const [id, over] of MARCHED) {
    it(`${id} ${JSON.stringify(over)} never steps over a point where the DE is <= 0`, () => {
      const k = kind(id);
      const a = args(k, over);
      const { center: c, radius: R } = k.bounds(a);
      const L = k.lipschitz(a);
      const f = (p: Vec3) => k.cpu(p, a);
      const rand = rng(5);
      const dt = 2e-3 * R;
      let hits = 0;
      const overshoots: string[] = [];
      for (let ray = 0; ray < 40; ray++) {
        const o = [rand() * 2 - 1, rand() * 2 - 1, rand() * 2 - 1];
        const ol = Math.hypot(...o) || 1;
        const from = o.map((v, j) => c[j] + (v / ol) * R * (ray % 3 === 0 ? 1.05 : 2.5));
        const to = [0, 1, 2].map((j) => c[j] + (rand() * 2 - 1) * 0.7 * R);
        const dl = Math.hypot(...to.map((v, j) => v - from[j]));
        const at = (t: number) => from.map((v, j) => v + ((to[j] - v) / dl) * t) as Vec3;
        for (let t = 0, s = 0; s < 300 && t < 5 * R; s++) {
          const d = f(at(t));
          if (d < 1e-5 * R) {
            hits++;
            break;
          }
          const step = d / L;
          for (let u = dt; u < step; u += dt) if (f(at(t + u)) <= 0) overshoots.push(`ray ${ray} at t = ${t + u}`);
          t += step;
        }
      }
      expect(overshoots).toEqual([]);
      expect(hits).toBeGreaterThan(0);
    });
  }
});

describe('fractal kinds: finite everywhere', () => {
  it('gives a finite value at the origin, on the axes, far away and at extreme params', () => {
    for (const k of fractalKinds as unknown as Prim[]) {
      const extremes: Args[] = [{}];
      for (const s of k.params) {
        if (s.type === 'float' || s.type === 'int') extremes.push({ [s.name]: s.min }, { [s.name]: s.max });
        if (s.type === 'enum') s.options.forEach((_, i) => extremes.push({ [s.name]: i }));
      }
      for (const over of extremes) {
        const a = args(k, over);
        const R = k.bounds(a).radius;
        const pts: Vec3[] = [[0, 0, 0]];
        for (const r of [1e-7, 0.3, 1, 3, 1e3].map((x) => x * R))
          pts.push([r, 0, 0], [0, r, 0], [0, 0, r], [-r, -r, r]);
        for (const p of pts) expect(Number.isFinite(k.cpu(p, a)), `${k.id} ${JSON.stringify(over)} at ${p}`).toBe(true);
      }
    }
  });
});
