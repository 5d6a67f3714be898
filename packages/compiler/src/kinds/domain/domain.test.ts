import { describe, expect, it } from 'vitest';
import type { Vec3 } from '@sdfgraph/graph';
import { collectLibrary, librarySource } from '../../emit/library.js';
import { encodeParam } from '../../ir/encode.js';
import { LIBRARY } from '../../generated/shaderSources.js';
import { length, maxComp, sub, vabs, vmax } from '../../math/glslMath.js';
import { glslangErrors } from '../../../testing/glslang.js';
import type { Bound, DomainDef, KindDef } from '../types.js';
import { domainKinds } from './index.js';
import { noiseMod289, noisePermute, VALUE_NOISE_MAX_GRADIENT, valueNoise3 } from './noise.js';
import { polySinCos } from '../../math/trig.js';

type Sdf = (p: Vec3) => number;
type Args = Record<string, number | Vec3>;

const kinds = domainKinds.filter((k): k is KindDef & DomainDef => k.role === 'domain');
const get = (id: string) =>
  kinds.find((k) => k.id === `domain.${id}`) ??
  (() => {
    throw new Error(id);
  })();
const args = (k: DomainDef, over: Args = {}): Args => ({
  ...Object.fromEntries(k.params.map((p) => [p.name, encodeParam(p, p.default)])),
  ...over,
});
/** The node's distance over child `f`, as the compiler composes it. */
const apply =
  (k: DomainDef, a: Args, f: Sdf): Sdf =>
  (p) => {
    const d = f(k.point ? k.point.cpu(p, a) : p);
    return k.distance ? k.distance.cpu(d, p, a) : d;
  };

let seed = 99;
const rnd = (lo = -1, hi = 1) => {
  seed = (Math.imul(seed, 1664525) + 1013904223) >>> 0;
  return lo + (seed / 2 ** 32) * (hi - lo);
};
const rndPoint = (r: number, c: Vec3 = [0, 0, 0]): Vec3 => [c[0] + rnd(-r, r), c[1] + rnd(-r, r), c[2] + rnd(-r, r)];
const sphere =
  (c: Vec3, r: number): Sdf =>
  (p) =>
    length(sub(p, c)) - r;
const box =
  (b: Vec3): Sdf =>
  (p) => {
    const q = sub(vabs(p), b);
    return length(vmax(q, 0)) + Math.min(maxComp(q), 0);
  };
const unit = sphere([0, 0, 0], 1);
const gradNorm = (f: Sdf, p: Vec3, h = 1e-6) =>
  Math.hypot(
    ...[0, 1, 2].map((j) => {
      const a = [...p] as Vec3;
      const b = [...p] as Vec3;
      a[j] += h;
      b[j] -= h;
      return (f(a) - f(b)) / (2 * h);
    }),
  );
const inside = (b: Bound, p: Vec3) => b === null || length(sub(p, b.center)) <= b.radius + 1e-9;

describe('domain catalog', () => {
  it('has every operator', () => {
    expect(kinds.map((k) => k.id.slice(7)).sort()).toEqual(
      [
        'translate',
        'rotate',
        'rotateEuler',
        'scale',
        'mirror',
        'repeat',
        'repeatLimited',
        'repeatPolar',
        'twist',
        'bend',
        'elongate',
        'round',
        'onion',
        'displaceSine',
        'displaceNoise',
      ].sort(),
    );
  });

  it('keeps translate unchanged', () => {
    const t = get('translate');
    expect(t.point!.glsl('p', { offset: 'o' })).toBe('(p - o)');
    expect(t.bounds({ center: [1, 2, 3], radius: 1 }, { offset: [1, 1, 1] })).toEqual({ center: [2, 3, 4], radius: 1 });
  });

  for (const version of ['100', '300'] as const) {
    it(`emits GLSL ES ${version} that glslangValidator accepts`, () => {
      for (const k of kinds) for (const l of k.lib) expect(LIBRARY[l], `${k.id}: ${l}`).toBeDefined();
      const uniforms: string[] = [];
      const body: string[] = [];
      kinds.forEach((k, i) => {
        const ga: Record<string, string> = {};
        for (const p of k.params) {
          const name = `u${i}_${p.name}`;
          uniforms.push(`uniform ${p.type === 'vec3' || p.type === 'color' ? 'vec3' : 'float'} ${name};`);
          ga[p.name] = name;
        }
        const q = k.point ? k.point.glsl('p', ga) : 'p';
        const d = k.distance ? k.distance.glsl(`length(q${i})`, 'p', ga) : `length(q${i})`;
        body.push(`  vec3 q${i} = ${q};`, `  s += ${d};`);
      });
      const lib = librarySource(collectLibrary(kinds.flatMap((k) => k.lib)));
      const head =
        version === '100'
          ? '#version 100\nprecision highp float;\n'
          : '#version 300 es\nprecision highp float;\nout vec4 o;\n';
      const out = version === '100' ? 'gl_FragColor' : 'o';
      const src =
        `${head}${uniforms.join('\n')}\n${lib}\nvoid main() {\n  vec3 p = vec3(0.1, 0.2, 0.3);\n  float s = 0.0;\n` +
        `${body.join('\n')}\n  ${out} = vec4(s);\n}\n`;
      expect(glslangErrors(src)).toBeNull();
    });
  }
});

describe('domain operators: known values', () => {
  it('scale 2 of the unit sphere is the exact distance to the radius-2 sphere', () => {
    const f = apply(get('scale'), { s: 2 }, unit);
    for (let i = 0; i < 200; i++) {
      const p = rndPoint(5);
      expect(f(p)).toBeCloseTo(length(p) - 2, 12);
    }
    expect(get('scale').bounds({ center: [1, 0, 0], radius: 1 }, { s: 2 })).toEqual({ center: [2, 0, 0], radius: 2 });
  });

  it('rotate turns the shape counter-clockwise about the axis (right-hand rule)', () => {
    const r = get('rotate');
    const a: Args = { axis: [0, 0, 2], angle: 90 };
    const f = apply(r, a, sphere([1, 0, 0], 0.25));
    expect(f([0, 1, 0])).toBeCloseTo(-0.25, 12);
    const b = r.bounds({ center: [1, 0, 0], radius: 0.25 }, a)!;
    b.center.forEach((c, i) => expect(c).toBeCloseTo([0, 1, 0][i], 12));
    // a zero axis falls back to y rather than scaling the point
    expect(r.point!.cpu([1, 0, 0], { axis: [0, 0, 0], angle: 90 }).map((c) => +c.toFixed(12))).toEqual([0, 0, 1]);
  });

  it('rotateEuler is R = Rx * Ry * Rz (three.js XYZ), inverted on the point', () => {
    const e = get('rotateEuler');
    const rad = (d: number) => (d * Math.PI) / 180;
    const Rx = (t: number) => [
      [1, 0, 0],
      [0, Math.cos(t), -Math.sin(t)],
      [0, Math.sin(t), Math.cos(t)],
    ];
    const Ry = (t: number) => [
      [Math.cos(t), 0, Math.sin(t)],
      [0, 1, 0],
      [-Math.sin(t), 0, Math.cos(t)],
    ];
    const Rz = (t: number) => [
      [Math.cos(t), -Math.sin(t), 0],
      [Math.sin(t), Math.cos(t), 0],
      [0, 0, 1],
    ];
    const mm = (A: number[][], B: number[][]) =>
      A.map((r) => [0, 1, 2].map((j) => r[0] * B[0][j] + r[1] * B[1][j] + r[2] * B[2][j]));
    const mv = (A: number[][], v: Vec3) => A.map((r) => r[0] * v[0] + r[1] * v[1] + r[2] * v[2]);
    for (let i = 0; i < 50; i++) {
      const ang: Vec3 = [rnd(-180, 180), rnd(-180, 180), rnd(-180, 180)];
      const R = mm(mm(Rx(rad(ang[0])), Ry(rad(ang[1]))), Rz(rad(ang[2])));
      const Rt = [0, 1, 2].map((i2) => [0, 1, 2].map((j) => R[j][i2]));
      const p = rndPoint(3);
      e.point!.cpu(p, { angles: ang }).forEach((c, j) => expect(c).toBeCloseTo(mv(Rt, p)[j], 7));
      e.bounds({ center: p, radius: 1 }, { angles: ang })!.center.forEach((c, j) =>
        expect(c).toBeCloseTo(mv(R, p)[j], 7),
      );
    }
  });

  it('mirror reflects across the chosen axes only', () => {
    const f = apply(get('mirror'), { x: 1, y: 0, z: 1 }, sphere([0.6, 0.3, 0.2], 0.5));
    for (let i = 0; i < 100; i++) {
      const [x, y, z] = rndPoint(2);
      expect(f([-x, y, -z])).toBe(f([x, y, z]));
      if (x > 0 && z > 0) expect(f([x, y, z])).toBe(sphere([0.6, 0.3, 0.2], 0.5)([x, y, z]));
    }
    expect(get('mirror').point!.glsl('p', { x: '1.0', y: '0.0', z: 'u' })).toBe('mix(p, abs(p), vec3(1.0, 0.0, u))');
  });

  it('repeat is periodic and unbounded; a period of 0 leaves an axis alone', () => {
    const period: Vec3 = [2, 3, 0];
    const f = apply(get('repeat'), { period }, unit);
    for (let i = 0; i < 200; i++) {
      const p = rndPoint(10);
      expect(f([p[0] + 2, p[1], p[2]])).toBeCloseTo(f(p), 9);
      expect(f([p[0], p[1] - 3, p[2]])).toBeCloseTo(f(p), 9);
    }
    expect(f([0, 0, 5])).toBeCloseTo(4, 12);
    expect(get('repeat').bounds({ center: [0, 0, 0], radius: 1 }, { period })).toBeNull();
    expect(get('repeat').bounds({ center: [0, 0, 0], radius: 1 }, { period: [0, 0, 0] })).toEqual({
      center: [0, 0, 0],
      radius: 1,
    });
  });

  it('repeatLimited repeats 2 * count + 1 times and stops', () => {
    const a = { period: [2, 2, 2] as Vec3, count: [2, 1, 0] as Vec3 };
    const f = apply(get('repeatLimited'), a, sphere([0, 0, 0], 0.5));
    for (const x of [-4, -2, 0, 2, 4]) for (const y of [-2, 0, 2]) expect(f([x, y, 0])).toBeCloseTo(-0.5, 12);
    expect(f([6, 0, 0])).toBeCloseTo(1.5, 12); // nearest copy is the last one at x = 4
    expect(f([0, 0, 2])).toBeCloseTo(1.5, 12);
  });

  it('repeatPolar has n-fold symmetry about y with copy 0 on +x', () => {
    const n = 5;
    const f = apply(get('repeatPolar'), { n }, sphere([2, 0, 0], 0.5));
    expect(f([2, 0, 0])).toBeCloseTo(-0.5, 12);
    const t = (2 * Math.PI) / n;
    for (let i = 0; i < 200; i++) {
      const p = rndPoint(3);
      const q: Vec3 = [Math.cos(t) * p[0] - Math.sin(t) * p[2], p[1], Math.sin(t) * p[0] + Math.cos(t) * p[2]];
      expect(f(q)).toBeCloseTo(f(p), 9);
    }
    expect(f([0, 1, 0])).toBeCloseTo(sphere([2, 0, 0], 0.5)([0, 1, 0]), 12); // on the axis
  });

  it('twist and bend with k = 0 are the identity', () => {
    for (const id of ['twist', 'bend'])
      for (let i = 0; i < 20; i++) {
        const p = rndPoint(3);
        expect(get(id).point!.cpu(p, { k: 0, extent: 1 })).toEqual(p);
      }
  });

  it('elongating a sphere gives a capsule', () => {
    const f = apply(get('elongate'), { h: [1, 0, 0] }, sphere([0, 0, 0], 0.5));
    const capsule = (p: Vec3) => length(sub(p, [Math.max(-1, Math.min(1, p[0])), 0, 0])) - 0.5;
    for (let i = 0; i < 200; i++) {
      const p = rndPoint(3);
      if (capsule(p) >= 0) expect(f(p)).toBeCloseTo(capsule(p), 12);
    }
  });

  it('round and onion offset the distance', () => {
    const b = box([0.5, 0.5, 0.5]);
    expect(apply(get('round'), { r: 0.1 }, b)([1, 0, 0])).toBeCloseTo(0.4, 12);
    expect(apply(get('onion'), { thickness: 0.1 }, b)([0, 0, 0])).toBeCloseTo(0.4, 12);
    expect(apply(get('onion'), { thickness: 0.1 }, b)([0.5, 0, 0])).toBeCloseTo(-0.1, 12);
  });
});

describe('domain operators: bounds and Lipschitz factors', () => {
  // Each case: params, a child (an exact distance with its bound), and where to sample.
  const offBall = { f: sphere([0.4, 0.3, -0.2], 0.6), b: { center: [0.4, 0.3, -0.2] as Vec3, radius: 0.6 } };
  const slab = { f: box([0.3, 1, 0.6]), b: { center: [0, 0, 0] as Vec3, radius: length([0.3, 1, 0.6]) } };
  const bar = { f: box([1, 0.2, 0.3]), b: { center: [0, 0, 0] as Vec3, radius: length([1, 0.2, 0.3]) } };
  const polarBall = { f: sphere([2, 0, 0], 0.5), b: { center: [2, 0, 0] as Vec3, radius: 0.5 } };
  const cases: { id: string; a: Args; child: typeof offBall; region?: (p: Vec3) => boolean }[] = [
    { id: 'translate', a: { offset: [0.5, -1, 2] }, child: offBall },
    { id: 'rotate', a: { axis: [1, 2, 3], angle: 70 }, child: offBall },
    { id: 'rotateEuler', a: { angles: [30, -60, 120] }, child: offBall },
    { id: 'scale', a: { s: 0.4 }, child: offBall },
    { id: 'scale', a: { s: 3 }, child: slab },
    { id: 'mirror', a: { x: 1, y: 1, z: 0 }, child: offBall },
    { id: 'repeat', a: { period: [2.5, 2.5, 0] }, child: slab },
    { id: 'repeatLimited', a: { period: [2, 2.5, 3], count: [1, 2, 0] }, child: slab },
    { id: 'repeatPolar', a: { n: 6 }, child: polarBall },
    {
      id: 'twist',
      a: { k: 3, extent: Math.hypot(0.3, 0.6) },
      child: slab,
      region: (p) => Math.hypot(p[0], p[2]) <= Math.hypot(0.3, 0.6),
    },
    { id: 'twist', a: { k: -1, extent: 1.2 }, child: offBall, region: (p) => Math.hypot(p[0], p[2]) <= 1.2 },
    {
      id: 'bend',
      a: { k: 1, extent: Math.hypot(1, 0.2) },
      child: bar,
      region: (p) => Math.hypot(p[0], p[1]) <= Math.hypot(1, 0.2),
    },
    { id: 'bend', a: { k: -2, extent: 1.5 }, child: offBall, region: (p) => Math.hypot(p[0], p[1]) <= 1.5 },
    { id: 'elongate', a: { h: [0.5, 0.2, 0] }, child: offBall },
    { id: 'round', a: { r: 0.3 }, child: slab },
    { id: 'onion', a: { thickness: 0.1 }, child: slab },
    { id: 'displaceSine', a: { amplitude: 0.1, frequency: 8 }, child: offBall },
    { id: 'displaceNoise', a: { amplitude: 0.15, frequency: 3 }, child: offBall },
    { id: 'displaceNoise', a: { amplitude: -0.05, frequency: 12 }, child: slab },
  ];

  it('covers every kind', () => expect(new Set(cases.map((c) => c.id)).size).toBe(kinds.length));

  for (const c of cases) {
    it(`${c.id} ${JSON.stringify(c.a)}: bound encloses the shape`, () => {
      const k = get(c.id);
      const a = args(k, c.a);
      const b = k.bounds(c.child.b, a);
      const f = apply(k, a, c.child.f);
      let hits = 0;
      for (let i = 0; i < 6000; i++) {
        // half near the bound (so small shapes are hit), half anywhere
        const p = b && i % 2 ? rndPoint(b.radius * 1.5, b.center) : rndPoint(4);
        if (f(p) <= 0) {
          hits++;
          expect(inside(b, p), `${p}`).toBe(true);
        }
      }
      expect(hits).toBeGreaterThan(0);
    });

    it(`${c.id} ${JSON.stringify(c.a)}: |grad| <= declared Lipschitz factor`, () => {
      const k = get(c.id);
      const a = args(k, c.a);
      const L = k.lipschitz(a);
      const f = apply(k, a, c.child.f);
      let worst = 0;
      for (let n = 0; n < 3000;) {
        const p = rndPoint(3);
        if (c.region && !c.region(p)) continue;
        n++;
        worst = Math.max(worst, gradNorm(f, p));
      }
      expect(worst).toBeLessThanOrEqual(L * (1 + 1e-4));
    });
  }

  it('the twist factor is the Jacobian norm, above sqrt(1 + (k r)^2)', () => {
    const k = get('twist');
    expect(k.lipschitz({ k: 2, extent: 1 })).toBeCloseTo(1 + Math.SQRT2, 12);
    expect(k.lipschitz({ k: 2, extent: 1 })).toBeGreaterThan(Math.sqrt(5));
    // The twist's point map alone attains it: stretch of a unit step along the worst direction.
    const b = 2;
    const smax = b / 2 + Math.sqrt(1 + (b * b) / 4);
    const map = (p: Vec3) => k.point!.cpu(p, { k: 2, extent: 1 });
    // at (1, 0, 0): columns are e_x, e_z and (0, 1, -2) (up to rotation); worst direction in the y/x-z plane
    let worst = 0;
    for (let t = 0; t < Math.PI; t += 0.001) {
      const dir: Vec3 = [0, Math.cos(t), Math.sin(t)];
      const h = 1e-6;
      const q1 = map([1 + h * dir[0], h * dir[1], h * dir[2]]);
      const q0 = map([1 - h * dir[0], -h * dir[1], -h * dir[2]]);
      worst = Math.max(worst, length(sub(q1, q0)) / (2 * h));
    }
    expect(worst).toBeCloseTo(smax, 4);
  });
});

describe('value noise', () => {
  const f32 = Math.fround;

  it('hashes with integers below 2^24 only, so float32 and float64 agree exactly', () => {
    for (let x = 0; x < 578; x++) {
      const v = (34 * x + 10) * x;
      expect(v).toBeLessThan(2 ** 24);
      expect(f32(34 * x + 10)).toBe(34 * x + 10);
      expect(f32(v)).toBe(v);
      const r = noisePermute(x);
      expect(Number.isInteger(r) && r >= 0 && r < 289).toBe(true);
    }
  });

  it('mod 289 survives a division that is off by a few ULPs (GLSL ES allows 2.5)', () => {
    const mod289Sloppy = (x: number, ulps: number) => {
      const q = f32(x / 289);
      const off = q * ulps * 2 ** -23;
      const r = x - 289 * Math.floor(f32(q + off));
      return r + 289 * (1 - (r < -0.5 ? 0 : 1)) - 289 * (r < 288.5 ? 0 : 1);
    };
    for (let x = -30000; x < 30000; x += 1) for (const u of [-3, 3]) expect(mod289Sloppy(x, u)).toBe(noiseMod289(x));
    for (let x = (34 * 577 + 10) * 577; x > 0; x -= 2311)
      for (const u of [-3, 3]) expect(mod289Sloppy(x, u)).toBe(noiseMod289(x));
  });

  it('stays in [-1, 1], is continuous across cell faces and its gradient is within the bound', () => {
    let worst = 0;
    for (let i = 0; i < 4000; i++) {
      const p = rndPoint(20);
      const n = valueNoise3(p);
      expect(Math.abs(n)).toBeLessThanOrEqual(1);
      worst = Math.max(worst, gradNorm(valueNoise3, p));
    }
    expect(worst).toBeLessThanOrEqual(VALUE_NOISE_MAX_GRADIENT);
    expect(worst).toBeGreaterThan(1); // the bound is not vacuous
    for (let i = 0; i < 200; i++) {
      const p = rndPoint(50);
      const face: Vec3 = [Math.round(p[0]), p[1], p[2]];
      expect(valueNoise3([face[0] - 1e-9, p[1], p[2]])).toBeCloseTo(valueNoise3([face[0] + 1e-9, p[1], p[2]]), 6);
    }
  });

  it('a float32 evaluation matches the CPU within 1e-5', () => {
    // Emulate GLSL float32: round after every operation of the interpolation (the hash is exact anyway).
    const mix32 = (a: number, b: number, t: number) => f32(f32(a * f32(1 - t)) + f32(b * t));
    const noise32 = (p: Vec3) => {
      const c = p.map((x) => Math.floor(f32(x)));
      const fr = p.map((x, j) => f32(f32(x) - c[j]));
      const u = fr.map((t) => f32(f32(t * t) * f32(3 - f32(2 * t))));
      const i = c.map(noiseMod289);
      const h = (x: number, y: number, z: number) =>
        f32(f32(noisePermute(noisePermute(noisePermute(i[0] + x) + i[1] + y) + i[2] + z) * f32(2 / 288)) - 1);
      const y0 = mix32(mix32(h(0, 0, 0), h(1, 0, 0), u[0]), mix32(h(0, 1, 0), h(1, 1, 0), u[0]), u[1]);
      const y1 = mix32(mix32(h(0, 0, 1), h(1, 0, 1), u[0]), mix32(h(0, 1, 1), h(1, 1, 1), u[0]), u[1]);
      return mix32(y0, y1, u[2]);
    };
    for (let i = 0; i < 4000; i++) {
      const p = rndPoint(40).map(f32) as Vec3;
      expect(Math.abs(noise32(p) - valueNoise3(p))).toBeLessThan(1e-5);
    }
  });
});

describe('polySinCos (sin/cos both sides follow instead of the built-ins)', () => {
  it('is accurate in float64 and follows the float32 evaluation to its rounding', () => {
    const f = Math.fround;
    const poly32 = (x: number): [number, number] => {
      // the GLSL, rounding after every operation
      const q = Math.floor(f(f(x * f(0.6366197723675814)) + 0.5));
      const r = f(x - f(q * f(1.5707963267948966)));
      const r2 = f(r * r);
      const horner = (cs: number[]) => cs.reduceRight((acc, c) => f(f(c) + f(r2 * acc)), 0);
      const s = f(
        r * horner([1, -0.16666666666666666, 0.008333333333333333, -0.0001984126984126984, 2.7557319223985893e-6]),
      );
      const c = horner([
        1, -0.5, 0.041666666666666664, -0.001388888888888889, 2.48015873015873e-5, -2.755731922398589e-7,
      ]);
      const m = q - 4 * Math.floor(q * 0.25);
      return m < 0.5 ? [s, c] : m < 1.5 ? [c, -s] : m < 2.5 ? [-s, -c] : [-c, s];
    };
    for (let x = -60; x < 60; x += 0.00731) {
      const [s, c] = polySinCos(x);
      expect(Math.abs(s - Math.sin(x))).toBeLessThan(1e-8);
      expect(Math.abs(c - Math.cos(x))).toBeLessThan(1e-8);
      const x32 = f(x);
      const [s32, c32] = poly32(x32);
      const [s64, c64] = polySinCos(x32);
      // the reduction x - q * pi/2 loses about one float32 ULP of x
      expect(Math.abs(s32 - s64)).toBeLessThan(1e-7 * (8 + Math.abs(x)));
      expect(Math.abs(c32 - c64)).toBeLessThan(1e-7 * (8 + Math.abs(x)));
    }
  });
});
