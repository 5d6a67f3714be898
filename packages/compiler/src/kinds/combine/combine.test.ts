import { describe, expect, it } from 'vitest';
import type { Vec3 } from '@sdfgraph/graph';
import { collectLibrary, librarySource } from '../../emit/library.js';
import { encodeParam } from '../../ir/encode.js';
import { length, sub } from '../../math/glslMath.js';
import { LIBRARY } from '../../generated/shaderSources.js';
import { glslangErrors } from '../../../testing/glslang.js';
import type { Bound, CombineDef, KindDef } from '../types.js';
import { combineKinds } from './index.js';

const byId = new Map(combineKinds.map((k) => [k.id, k]));
const get = (id: string) => {
  const k = byId.get(id);
  if (!k || k.role !== 'combine') throw new Error(`no combinator ${id}`);
  return k as CombineDef;
};
const combinators = combineKinds.filter((k): k is KindDef & CombineDef => k.role === 'combine');
const defaults = (k: CombineDef) => Object.fromEntries(k.params.map((p) => [p.name, encodeParam(p, p.default)]));
const withBlend = (k: CombineDef, v: number) => Object.fromEntries(k.params.map((p) => [p.name, v]));

let seed = 12345;
const rnd = (lo = -1, hi = 1) => {
  seed = (Math.imul(seed, 1664525) + 1013904223) >>> 0;
  return lo + (seed / 2 ** 32) * (hi - lo);
};
const rndPoint = (r: number): Vec3 => [rnd(-r, r), rnd(-r, r), rnd(-r, r)];
const sphereSdf = (c: Vec3, r: number) => (p: Vec3) => length(sub(p, c)) - r;
const inside = (b: Bound, p: Vec3, eps = 1e-9) => b === null || length(sub(p, b.center)) <= b.radius + eps;

const IDS = [
  'union',
  'smoothUnion',
  'chamferUnion',
  'roundUnion',
  'intersection',
  'smoothIntersection',
  'chamferIntersection',
  'roundIntersection',
  'subtraction',
  'smoothSubtraction',
  'chamferSubtraction',
  'roundSubtraction',
];

describe('combinator catalog', () => {
  it('has every variant of union, intersection and subtraction, plus the n-ary union', () => {
    expect(combinators.map((k) => k.id).sort()).toEqual(IDS.map((s) => `op.${s}`).sort());
    expect(byId.get('op.unionN')?.role).toBe('union');
    expect(get('op.union').hardUnion).toBe(true);
  });

  for (const version of ['100', '300'] as const) {
    it(`emits GLSL ES ${version} that glslangValidator accepts`, () => {
      for (const k of combinators) for (const l of k.lib) expect(LIBRARY[l], `${k.id}: ${l}`).toBeDefined();
      const uniforms: string[] = [];
      const body: string[] = [];
      combinators.forEach((k, i) => {
        const ga = Object.fromEntries(k.params.map((p) => [p.name, `u${i}_${p.name}`]));
        for (const p of k.params) uniforms.push(`uniform float u${i}_${p.name};`);
        body.push(`  s += ${k.glsl('da', 'db', ga)} + ${k.blend.glsl('da', 'db', ga)};`);
      });
      const lib = librarySource(collectLibrary(combinators.flatMap((k) => k.lib)));
      const head =
        version === '100'
          ? '#version 100\nprecision highp float;\n'
          : '#version 300 es\nprecision highp float;\nout vec4 o;\n';
      const out = version === '100' ? 'gl_FragColor' : 'o';
      const src =
        `${head}uniform float da;\nuniform float db;\n${uniforms.join('\n')}\n${lib}\nvoid main() {\n  float s = ` +
        `0.0;\n${body.join('\n')}\n  ${out} = vec4(s);\n}\n`;
      expect(glslangErrors(src)).toBeNull();
    });
  }

  it('keeps the existing kinds unchanged', () => {
    expect(get('op.union').glsl('a', 'b', {})).toBe('min(a, b)');
    expect(get('op.smoothUnion').glsl('a', 'b', { k: 'k' })).toBe('opSmoothUnion(a, b, k)');
    expect(get('op.smoothUnion').params.map((p) => p.name)).toEqual(['k']);
  });
});

describe('combinator values', () => {
  const pairs = Array.from({ length: 400 }, () => [rnd(-3, 3), rnd(-3, 3)] as const);

  it('soft variants with size 0 equal the hard ones (chamfer and round: except inside both terms)', () => {
    for (const op of ['Union', 'Intersection', 'Subtraction']) {
      const hard = get(`op.${op.toLowerCase()}`);
      for (const v of ['smooth', 'chamfer', 'round']) {
        const soft = get(`op.${v}${op}`);
        for (const [a, b] of pairs) {
          const insideBoth =
            v !== 'smooth' &&
            (op === 'Union' ? a < 0 && b < 0 : op === 'Intersection' ? a > 0 && b > 0 : a > 0 && b < 0);
          if (insideBoth) continue;
          expect(soft.cpu(a, b, withBlend(soft, 0)), `${soft.id}(${a}, ${b})`).toBeCloseTo(hard.cpu(a, b, {}), 5);
        }
      }
    }
  });

  it('matches known values', () => {
    expect(get('op.smoothUnion').cpu(0, 0, { k: 0.4 })).toBeCloseTo(-0.1, 12); // bulge k/4
    expect(get('op.smoothIntersection').cpu(0, 0, { k: 0.4 })).toBeCloseTo(0.1, 12);
    expect(get('op.chamferUnion').cpu(0, 0, { k: 0.4 })).toBeCloseTo(-0.4 * Math.SQRT1_2, 12);
    expect(get('op.roundUnion').cpu(0, 0, { r: 0.4 })).toBeCloseTo(0.4 - 0.4 * Math.SQRT2, 12);
    expect(get('op.subtraction').cpu(0.5, -0.2, {})).toBe(0.5);
    expect(get('op.subtraction').cpu(-0.5, -0.2, {})).toBe(0.2);
    // far from the seam the soft variants are the hard ones
    for (const v of ['smooth', 'chamfer', 'round'])
      expect(get(`op.${v}Union`).cpu(0.1, 5, withBlend(get(`op.${v}Union`), 0.3))).toBeCloseTo(0.1, 12);
  });

  it('subtracting a shape from itself leaves nothing (>= 0 everywhere)', () => {
    const f = sphereSdf([0.2, -0.1, 0.3], 1);
    for (const id of ['subtraction', 'smoothSubtraction', 'chamferSubtraction', 'roundSubtraction']) {
      const k = get(`op.${id}`);
      for (let i = 0; i < 500; i++) {
        const d = f(rndPoint(2.5));
        expect(k.cpu(d, d, defaults(k)), id).toBeGreaterThanOrEqual(0);
      }
    }
  });

  it('blends b by a step for hard variants and a continuous ramp for soft ones', () => {
    expect(get('op.union').blend.cpu(1, 0, {})).toBe(1);
    expect(get('op.union').blend.cpu(0, 1, {})).toBe(0);
    expect(get('op.intersection').blend.cpu(0, 1, {})).toBe(1);
    expect(get('op.subtraction').blend.cpu(0.1, -0.5, {})).toBe(1); // on the carved face: b's
    expect(get('op.subtraction').blend.cpu(0.1, 0.5, {})).toBe(0);
    for (const k of combinators) {
      for (const [a, b] of pairs) {
        const w = k.blend.cpu(a, b, defaults(k));
        expect(w).toBeGreaterThanOrEqual(0);
        expect(w).toBeLessThanOrEqual(1);
        if (k.params.length) expect(Math.abs(k.blend.cpu(a + 1e-6, b, defaults(k)) - w), k.id).toBeLessThan(1e-4);
      }
    }
  });

  it('smooth blend weights are the smin weights, so colour follows the blended surface', () => {
    const k = 0.5;
    for (const [a, b] of pairs) {
      const w = get('op.smoothUnion').blend.cpu(a, b, { k });
      expect(get('op.smoothUnion').cpu(a, b, { k })).toBeCloseTo(a * (1 - w) + b * w - k * w * (1 - w), 9);
      const wi = get('op.smoothIntersection').blend.cpu(a, b, { k });
      expect(get('op.smoothIntersection').cpu(a, b, { k })).toBeCloseTo(a * (1 - wi) + b * wi + k * wi * (1 - wi), 9);
    }
  });
});

describe('combinator bounds and Lipschitz factors', () => {
  const scenes = Array.from({ length: 30 }, () => {
    const ca = rndPoint(1);
    const cb = rndPoint(1);
    const ra = rnd(0.2, 1);
    const rb = rnd(0.2, 1);
    return {
      fa: sphereSdf(ca, ra),
      fb: sphereSdf(cb, rb),
      ba: { center: ca, radius: ra },
      bb: { center: cb, radius: rb },
    };
  });

  it('bounds enclose every point where the result is <= 0', () => {
    for (const k of combinators) {
      for (const size of [0, 0.3, 1.5]) {
        const args = withBlend(k, size);
        for (const s of scenes) {
          const b = k.bounds(s.ba, s.bb, args);
          for (let i = 0; i < 300; i++) {
            const p = rndPoint(3.5);
            if (k.cpu(s.fa(p), s.fb(p), args) <= 0) expect(inside(b, p), `${k.id} k=${size} at ${p}`).toBe(true);
          }
        }
      }
    }
  });

  it('finite-difference gradients stay within the declared factor', () => {
    const h = 1e-6;
    for (const k of combinators) {
      const args = withBlend(k, 0.5);
      const L = k.lipschitz(args);
      let worst = 0;
      for (const s of scenes) {
        const f = (p: Vec3) => k.cpu(s.fa(p), s.fb(p), args);
        for (let i = 0; i < 200; i++) {
          const p = rndPoint(2.5);
          const g = [0, 1, 2].map((j) => {
            const q1 = [...p] as Vec3;
            const q0 = [...p] as Vec3;
            q1[j] += h;
            q0[j] -= h;
            return (f(q1) - f(q0)) / (2 * h);
          });
          worst = Math.max(worst, Math.hypot(...g));
        }
      }
      expect(worst, k.id).toBeLessThanOrEqual(L * (1 + 1e-4));
    }
  });

  it('chamfer and round blends really need their sqrt(2) factor where gradients align', () => {
    // a = x, b = x + 0.1: parallel surfaces, one just inside the other.
    const g = (k: CombineDef) =>
      (k.cpu(0.05 + 1e-6, 0.15 + 1e-6, withBlend(k, 0.5)) - k.cpu(0.05 - 1e-6, 0.15 - 1e-6, withBlend(k, 0.5))) / 2e-6;
    expect(g(get('op.chamferUnion'))).toBeGreaterThan(1.3);
    expect(g(get('op.roundUnion'))).toBeGreaterThan(1.3);
  });
});
