import { readFileSync } from 'node:fs';
import type { Vec3 } from '@sdfgraph/graph';
import { describe, expect, it } from 'vitest';
import { box } from '../primitives/box.js';
import type { KindDef, PrimitiveDef } from '../types.js';
import { fractalKinds } from './index.js';
import { juliaRadius } from './julia.js';
import { polySinCos } from '../../math/trig.js';
import { tetraPlanes } from './tetra.js';

type Args = Record<string, number | Vec3>;
type Prim = Omit<PrimitiveDef, 'cpu' | 'bounds' | 'lipschitz'> & {
  cpu: (p: Vec3, a: Args) => number;
  bounds: (a: Args) => { center: Vec3; radius: number } | null;
  lipschitz: (a: Args) => number;
};

const kind = (id: string): Prim => fractalKinds.find((k: KindDef) => k.id === id) as unknown as Prim;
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
const randomIn = (rand: () => number, c: Vec3, r: number): Vec3 =>
  [0, 1, 2].map((j) => c[j] + (rand() * 2 - 1) * r) as Vec3;
const glslOf = (fn: string) =>
  readFileSync(new URL(`../../../../../shaders/lib/fractals/${fn}.glsl`, import.meta.url), 'utf8');

/**
 * Surface points the way a renderer finds them: rays from a sphere of radius 2r around c towards random points
 * within r, marched with f / L until f < 1e-6 r.
 */
function surfacePoints(f: (p: Vec3) => number, L: number, c: Vec3, r: number, rays: number): Vec3[] {
  const rand = rng(7);
  const out: Vec3[] = [];
  for (let i = 0; i < rays; i++) {
    const o = randomIn(rand, [0, 0, 0], 1);
    const ol = Math.hypot(...o) || 1;
    const from = o.map((v, j) => c[j] + (v / ol) * 2 * r) as Vec3;
    const to = randomIn(rand, c, r * 0.6);
    const d = to.map((v, j) => v - from[j]);
    const dl = Math.hypot(...d);
    for (let t = 0, s = 0; s < 300 && t < 4 * r; s++) {
      const p = from.map((v, j) => v + (d[j] / dl) * t) as Vec3;
      const fp = f(p);
      if (fp < 1e-6 * r) {
        out.push(p);
        break;
      }
      t += fp / L;
    }
  }
  return out;
}

/** Param sets each kind is checked with, beyond its defaults. */
const CASES: Record<string, Args[]> = {
  'fractal.menger': [{}, { iterations: 0 }, { iterations: 8, size: 2.5 }],
  'fractal.sierpinski': [{}, { iterations: 16, scale: 1.5 }, { scale: 2.5, iterations: 4, size: 0.4 }],
  'fractal.mandelbulb': [{}, { power: 2 }, { power: 16, iterations: 16, bailout: 12 }, { iterations: 0 }],
  'fractal.mandelbox': [
    {},
    { scale: -1.5, iterations: 16 },
    { scale: -2.5, iterations: 15 },
    { scale: 3 },
    { scale: 1.5, minRadius: 0.2, fixedRadius: 1.5 },
  ],
  'fractal.julia': [
    {},
    { c: [-0.291, -0.399, 0.339], cw: 0.437, iterations: 16 },
    { c: [-1.2, 0.1, 0.1], cw: 0 },
    { iterations: 0 },
  ],
  'fractal.kifs': [
    {},
    { fold: 0, scale: 2, offset: [2, 2, 2], iterations: 6 },
    { fold: 0, scale: 2.5, offset: [1, 1.2, 0.8], rotation: [5, -7, 12] },
    { fold: 1, scale: 2, rotation: [20, 10, 5] },
    { fold: 2, scale: 2.2, offset: [1, 0.3, 0.2], rotation: [0, 30, 0] },
    { fold: 3, rotation: [10, 20, 0], offset: [1.2, 0.8, 1.5] },
  ],
  'fractal.torusKnot': [
    {},
    { p: 3, q: 7, amplitude: 0.05, frequency: 30 },
    { p: 1, q: 1, amplitude: 0 },
    { p: 8, q: 7, tubeRadius: 0.05 },
  ],
  'fractal.uShape': [{}, { width: 2, height: 0.2, radius: 0.5 }, { width: 0.5, height: 3, radius: 0.1 }],
};

describe('fractal kinds: definitions', () => {
  it('lists every kind once, each with a case table', () => {
    expect(fractalKinds.map((k) => k.id).sort()).toEqual(Object.keys(CASES).sort());
  });

  for (const k of fractalKinds as unknown as Prim[]) {
    it(`${k.id} is a fractal primitive whose GLSL cites its source and calls its library function`, () => {
      expect(k.role).toBe('primitive');
      expect(k.category).toBe('fractals');
      expect(k.id.startsWith('fractal.')).toBe(true);
      const [fn] = k.lib;
      expect(k.lib).toHaveLength(1);
      const code = glslOf(fn);
      expect(code.split('\n')[0]).toMatch(/^\/\/ .*(Source|sdfgraph)/);
      expect(code).toMatch(new RegExp(`^(float|vec2) ${fn}\\(`, 'm'));
      const names = k.params.map((s) => `A_${s.name}`);
      expect(k.glsl('P', Object.fromEntries(k.params.map((s) => [s.name, `A_${s.name}`])))).toBe(
        `${fn}(P, ${names.join(', ')})`,
      );
    });
  }

  it('uses no GLSL that ES 1.00 lacks, and loops run to the int param caps', () => {
    for (const k of fractalKinds as unknown as Prim[]) {
      const code = glslOf(k.lib[0]).replace(/\/\/.*$/gm, '');
      expect(code).not.toMatch(/\b(round|trunc|uint|switch|inverse)\b|<<|>>|[^|]\|[^|]|[^&]&[^&]/);
      const caps = [...code.matchAll(/for \(int (\w) = 0; \1 < (\d+); \1\+\+\) \{\n\s*if \(float\(\1\) >= (\w+)/g)].map(
        (m) => [m[3], +m[2]],
      );
      const ints = k.params.filter((s) => s.type === 'int');
      for (const s of ints)
        expect(caps).toContainEqual([s.name === 'p' || s.name === 'q' ? s.name : 'iterations', s.max]);
    }
  });

  it('respects the int caps on the CPU too (counts beyond them change nothing)', () => {
    const p: Vec3 = [0.31, -0.27, 0.44];
    for (const k of fractalKinds as unknown as Prim[]) {
      for (const s of k.params) {
        if (s.type !== 'int') continue;
        expect(k.cpu(p, args(k, { [s.name]: s.max + 5 }))).toBe(k.cpu(p, args(k, { [s.name]: s.max })));
      }
    }
  });
});

describe('fractal kinds: known values', () => {
  const rand = rng(3);
  const pts = Array.from({ length: 200 }, () => randomIn(rand, [0, 0, 0], 2));

  it('menger with 0 iterations is the box; the centre is a hole; far away it is the box distance', () => {
    const m = kind('fractal.menger');
    const b = box as unknown as Prim;
    for (const p of pts)
      expect(m.cpu(p, args(m, { iterations: 0, size: 0.7 }))).toBeCloseTo(b.cpu(p, { size: [0.7, 0.7, 0.7] }), 12);
    expect(m.cpu([0, 0, 0], args(m))).toBeGreaterThan(0);
    expect(m.cpu([1, 1, 1], args(m))).toBeCloseTo(0, 12);
    expect(m.cpu([10, 0, 0], args(m))).toBeCloseTo(9, 9);
  });

  it('sierpinski with 0 iterations is the tetrahedron; its vertices stay on the surface', () => {
    const s = kind('fractal.sierpinski');
    for (const p of pts) expect(s.cpu(p, args(s, { iterations: 0 }))).toBeCloseTo(tetraPlanes(p), 12);
    for (const n of [1, 5, 16])
      expect(s.cpu([1.5, -1.5, -1.5], args(s, { iterations: n, size: 1.5 }))).toBeCloseTo(0, 9);
    expect(s.cpu([0, 0, 0], args(s))).toBeGreaterThan(0);
  });

  it('kifs: the tetrahedral fold without rotation is the sierpinski; the box fold touches the origin', () => {
    const k = kind('fractal.kifs');
    const s = kind('fractal.sierpinski');
    for (const p of pts)
      expect(k.cpu(p, args(k, { fold: 1, scale: 2, iterations: 6 }))).toBeCloseTo(
        s.cpu(p, args(s, { iterations: 6 })),
        12,
      );
    expect(k.cpu([0, 0, 0], args(k, { fold: 0, scale: 2, iterations: 1 }))).toBeCloseTo(0, 12);
  });

  it('kifs with the menger fold carves the same sponge as the menger kind', () => {
    const k = kind('fractal.kifs');
    const m = kind('fractal.menger');
    for (const p of pts.map((p) => p.map((v) => v * 0.6) as Vec3)) {
      const a = m.cpu(p, args(m, { iterations: 3 }));
      if (Math.abs(a) > 1e-6) expect(Math.sign(k.cpu(p, args(k, { iterations: 3 })))).toBe(Math.sign(a));
    }
  });

  it('mandelbulb: the origin is inside, iterations 0 is the unit sphere, far away about |p| - 1', () => {
    const b = kind('fractal.mandelbulb');
    expect(b.cpu([0, 0, 0], args(b))).toBeLessThanOrEqual(0);
    expect(b.cpu([0.2, 0.1, -0.1], args(b))).toBeLessThan(0);
    expect(b.cpu([0.99, 0, 0], args(b, { iterations: 0 }))).toBeLessThan(0);
    expect(b.cpu([1.01, 0, 0], args(b, { iterations: 0 }))).toBeGreaterThan(0);
    const far = b.cpu([30, 5, 0], args(b));
    expect(far).toBeGreaterThan(0.9 * (Math.hypot(30, 5) - 1.2));
    expect(far).toBeLessThanOrEqual(Math.hypot(30, 5));
  });

  it('mandelbox: the origin is inside; outside its cube it is the cube distance', () => {
    const b = kind('fractal.mandelbox');
    expect(b.cpu([0, 0, 0], args(b))).toBeLessThan(0);
    expect(b.cpu([10, 0, 0], args(b))).toBeCloseTo(4, 9);
    expect(b.cpu([3, 0, 0], args(b, { scale: -1.5 }))).toBeCloseTo(1, 9);
  });

  it('julia: the default set holds the origin; iterations 0 is the escape sphere; the DE stays finite at z = 0', () => {
    const j = kind('fractal.julia');
    expect(j.cpu([0, 0, 0], args(j))).toBeLessThan(0);
    const R = juliaRadius(args(j).c as Vec3, args(j).cw as number);
    expect(j.cpu([0.99 * R, 0, 0], args(j, { iterations: 0 }))).toBeLessThan(0);
    expect(j.cpu([1.01 * R, 0, 0], args(j, { iterations: 0 }))).toBeGreaterThan(0);
    const dust = args(j, { c: [-0.291, -0.399, 0.339], cw: 0.437, iterations: 16 });
    expect(Number.isFinite(j.cpu([0, 0, 0], dust))).toBe(true);
    expect(j.cpu([0, 0, 0], dust)).toBeLessThanOrEqual(kind('fractal.julia').bounds(dust)!.radius);
  });

  it('julia: no point of the filled set reads outside, whatever the iteration count (the level is |z_N| = R, not 1)', () => {
    const j = kind('fractal.julia');
    const rand = rng(13);
    for (const over of [{}, { c: [-0.4, 0.2, 0.4] as Vec3, cw: -0.3 }]) {
      const a = args(j, over);
      const [cx, cy, cz] = a.c as Vec3;
      const cw = a.cw as number;
      const R = juliaRadius([cx, cy, cz], cw);
      // in the filled set K: the orbit never leaves |z| <= R (outside it, it grows for ever)
      const inSet = (p: Vec3) => {
        let [x, y, z, w] = [p[0], p[1], p[2], 0];
        for (let i = 0; i < 400; i++) {
          if (x * x + y * y + z * z + w * w > R * R) return false;
          [x, y, z, w] = [x * x - y * y - z * z - w * w + cx, 2 * x * y + cy, 2 * x * z + cz, 2 * x * w + cw];
        }
        return true;
      };
      const inside = Array.from({ length: 3000 }, () => randomIn(rand, [0, 0, 0], R)).filter(inSet);
      expect(inside.length).toBeGreaterThan(100);
      for (const iterations of [1, 3, 6, 10, 16])
        for (const p of inside) expect(j.cpu(p, { ...a, iterations }), `${p}`).toBeLessThanOrEqual(0);
    }
  });

  it('torus knot: the curve is the tube axis and its offset by the tube radius is the surface', () => {
    const k = kind('fractal.torusKnot');
    for (const [p, q] of [
      [2, 3],
      [3, 2],
      [3, 5],
      [1, 4],
      [5, 1],
    ]) {
      const a = args(k, { p, q, amplitude: 0 });
      const [R, m, r] = [a.majorRadius, a.minorRadius, a.tubeRadius] as number[];
      for (let i = 0; i < 40; i++) {
        const t = (i / 40) * 2 * Math.PI;
        const c = R + m * Math.cos(q * t);
        const on: Vec3 = [c * Math.cos(p * t), m * Math.sin(q * t), c * Math.sin(p * t)];
        expect(k.cpu(on, a)).toBeCloseTo(-r, 6);
        const out = Math.hypot(on[0], on[2]);
        const n: Vec3 = [(on[0] / out) * Math.cos(q * t), Math.sin(q * t), (on[2] / out) * Math.cos(q * t)];
        expect(Math.abs(k.cpu(on.map((v, j) => v + n[j] * r) as Vec3, a))).toBeLessThan(0.06 * r);
      }
    }
    expect(k.lipschitz(args(k, { amplitude: 0.1, frequency: 20 }))).toBeCloseTo(
      k.lipschitz(args(k, { amplitude: 0 })) + 2,
      12,
    );
  });

  it('u-shape is exact at the bend, between the legs and above a leg', () => {
    const u = kind('fractal.uShape');
    const a = args(u, { width: 2, height: 1, radius: 0.25 });
    expect(u.cpu([0, -1, 0], a)).toBeCloseTo(-0.25, 12);
    expect(u.cpu([0, 0.5, 0], a)).toBeCloseTo(0.75, 12);
    expect(u.cpu([-1, 3, 0], a)).toBeCloseTo(1.75, 12);
    expect(u.cpu([0, -1, 2], a)).toBeCloseTo(1.75, 12);
  });

  it('polySinCos matches sin and cos to 1e-8', () => {
    for (let x = -200; x < 200; x += 0.0137) {
      const [s, c] = polySinCos(x);
      expect(Math.abs(s - Math.sin(x)) + Math.abs(c - Math.cos(x))).toBeLessThan(1e-8);
    }
  });
});

describe('fractal kinds: bounds', () => {
  for (const [id, cases] of Object.entries(CASES)) {
    it(`${id}: the bound holds every surface point, and the DE is positive outside it`, () => {
      const k = kind(id);
      for (const over of cases) {
        const a = args(k, over);
        const b = k.bounds(a)!;
        const f = (p: Vec3) => k.cpu(p, a);
        const surf = surfacePoints(f, k.lipschitz(a), b.center, b.radius, 60);
        expect(surf.length, JSON.stringify(over)).toBeGreaterThan(1);
        for (const p of surf)
          expect(Math.hypot(p[0] - b.center[0], p[1] - b.center[1], p[2] - b.center[2])).toBeLessThanOrEqual(
            b.radius * (1 + 1e-5),
          );
        const rand = rng(11);
        for (let i = 0; i < 300; i++) {
          const d = randomIn(rand, [0, 0, 0], 1);
          const l = Math.hypot(...d) || 1;
          const s = b.radius * (1.0001 + 2 * rand());
          expect(f(b.center.map((c, j) => c + (d[j] / l) * s) as Vec3)).toBeGreaterThan(0);
        }
      }
    });
  }
});
