import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import type { ParamSpec, Vec3 } from '@sdfgraph/graph';
import { describe, expect, it } from 'vitest';
import { add, dot, length, scale, sub } from '../../math/glslMath.js';
import { glslangErrors } from '../../../testing/glslang.js';
import type { PrimitiveDef, Sphere } from '../types.js';
import { primitiveKinds } from './index.js';

type Args = Record<string, number | Vec3>;
const KINDS = primitiveKinds as unknown as PrimitiveDef[];
const kind = (id: string) => KINDS.find((k) => k.id === id)!;
const UNBOUNDED = ['sdf.cylinder', 'sdf.plane'];

const LIB_DIR = fileURLToPath(new URL('../../../../../shaders/lib/', import.meta.url));
/** The group folder under shaders/lib that holds a library function (primitives use shared helpers too). */
const libGroup = (fn: string) => readdirSync(LIB_DIR).find((g) => existsSync(`${LIB_DIR}${g}/${fn}.glsl`));
const libSource = (fn: string) => readFileSync(`${LIB_DIR}${libGroup(fn)}/${fn}.glsl`, 'utf8');

/** Tubes and frames are exact inside only while they do not overlap themselves (their param docs say so). */
function exactInside(id: string, a: Args): boolean {
  if (id === 'sdf.boxFrame') return (a.thickness as number) < 0.5 * Math.min(...(a.size as Vec3));
  const [R, r] = [a.majorRadius as number, a.minorRadius as number];
  if (id === 'sdf.torus' || id === 'sdf.link') return r <= R;
  // The capped torus's round ends also overlap once the gap between them (2 R sin angle, past 90 degrees) is under 2 r.
  if (id === 'sdf.cappedTorus')
    return r <= R && ((a.angle as number) <= 90 || r <= R * Math.sin(((a.angle as number) * Math.PI) / 180));
  return true;
}

/** Deterministic uniform numbers in [0, 1) (mulberry32). */
function rng(seed: number): () => number {
  return () => {
    seed = (seed + 0x6d2b79f5) | 0;
    let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const defaults = (k: PrimitiveDef): Args =>
  Object.fromEntries(k.params.map((p) => [p.name, p.default as number | Vec3]));

/** A random value for a param: angles over their whole range, lengths between tiny and twice the default. */
function randomValue(p: ParamSpec, r: () => number): number | Vec3 {
  if (p.type !== 'float' && p.type !== 'vec3') throw new Error(`unexpected param type ${p.type}`);
  const one = (): number => {
    if (p.doc?.includes('degrees')) return p.min! + r() * (p.max! - p.min!);
    if (p.min! < 0) return 2 * r() - 1;
    const d = p.type === 'float' ? p.default : Math.max(...p.default);
    const lo = Math.max(p.min!, 0.02);
    return lo + r() * (Math.max(2 * d, 0.5) - lo);
  };
  return p.type === 'float' ? one() : [one(), one(), one()];
}

/** Default args first, then random ones. */
function argSets(k: PrimitiveDef, n: number, seed: number): Args[] {
  const r = rng(seed);
  return [
    defaults(k),
    ...Array.from({ length: n }, () => Object.fromEntries(k.params.map((p) => [p.name, randomValue(p, r)]))),
  ];
}

const randomDir = (r: () => number): Vec3 => {
  for (;;) {
    const v: Vec3 = [2 * r() - 1, 2 * r() - 1, 2 * r() - 1];
    const l = length(v);
    if (l > 0.1 && l <= 1) return scale(v, 1 / l);
  }
};

/** Central-difference gradient. */
function gradient(f: (p: Vec3) => number, p: Vec3, h = 1e-6): Vec3 {
  const g = (i: number) => {
    const e: Vec3 = [0, 0, 0];
    e[i] = h;
    return (f(add(p, e)) - f(sub(p, e))) / (2 * h);
  };
  return [g(0), g(1), g(2)];
}

/** Surface points: sign changes along random lines through the region, refined by bisection. */
function surfacePoints(f: (p: Vec3) => number, center: Vec3, reach: number, r: () => number, lines = 150): Vec3[] {
  const out: Vec3[] = [];
  const steps = 200;
  for (let l = 0; l < lines; l++) {
    const origin = add(center, scale(randomDir(r), reach * r() * 0.5));
    const dir = randomDir(r);
    const at = (t: number) => add(origin, scale(dir, t));
    let t0 = -reach;
    let f0 = f(at(t0));
    for (let s = 1; s <= steps; s++) {
      const t1 = -reach + (2 * reach * s) / steps;
      const f1 = f(at(t1));
      if (f0 < 0 !== f1 < 0) {
        let [a, b, fa] = [t0, t1, f0];
        for (let i = 0; i < 60; i++) {
          const m = (a + b) / 2;
          const fm = f(at(m));
          if (fa < 0 === fm < 0) [a, fa] = [m, fm];
          else b = m;
        }
        out.push(at((a + b) / 2));
      }
      [t0, f0] = [t1, f1];
    }
  }
  return out;
}

/** Region where the interesting behaviour is: the bound grown, or a box around the origin when unbounded. */
const region = (b: Sphere | null): Sphere =>
  b ? { center: b.center, radius: 2 * b.radius + 0.1 } : { center: [0, 0, 0], radius: 3 };
const randomPoint = (s: Sphere, r: () => number): Vec3 => add(s.center, scale(randomDir(r), s.radius * Math.cbrt(r())));

describe('primitive definitions', () => {
  it('lists every primitive once, with Title Case titles and sized params', () => {
    const ids = KINDS.map((k) => k.id);
    expect(new Set(ids).size).toBe(ids.length);
    expect(ids.sort()).toEqual(
      [
        'box',
        'boxFrame',
        'cappedCone',
        'cappedCylinder',
        'cappedTorus',
        'capsule',
        'cone',
        'cylinder',
        'ellipsoid',
        'hexPrism',
        'link',
        'octahedron',
        'plane',
        'pyramid',
        'roundBox',
        'roundCone',
        'roundedCylinder',
        'solidAngle',
        'sphere',
        'torus',
        'triPrism',
      ].map((n) => `sdf.${n}`),
    );
    for (const k of KINDS) {
      expect(k.role).toBe('primitive');
      expect(k.category).toBe('primitives');
      expect(k.title, k.id).toMatch(/^[A-Z][a-z]*( [A-Z][a-z]*)*$/);
      for (const p of k.params) {
        if (p.type !== 'float' && p.type !== 'vec3') throw new Error(`${k.id}.${p.name}: ${p.type}`);
        expect(p.step, `${k.id}.${p.name}`).toBeGreaterThan(0);
        expect(p.max, `${k.id}.${p.name}`).toBeGreaterThan(p.min!);
        if (p.doc?.includes('degrees')) expect(p.max, `${k.id}.${p.name}`).toBeLessThanOrEqual(180);
      }
    }
  });

  it('names library files that exist, cite their source and are all used by the GLSL', () => {
    for (const k of KINDS) {
      const call = k.glsl('p', Object.fromEntries(k.params.map((p) => [p.name, `u_${p.name}`])));
      for (const fn of k.lib) {
        expect(libGroup(fn), fn).toBeDefined();
        const text = libSource(fn);
        if (libGroup(fn) === 'primitives') {
          expect(text.split('\n')[0], fn).toMatch(
            /^\/\/ (Exact|Bound) .*Source: Quilez, ".+" \(iquilezles\.org\/articles\/[a-z]+\)/,
          );
        }
        expect(text, fn).toMatch(new RegExp(`^(float|vec2) ${fn}\\(`, 'm'));
        expect(call, k.id).toContain(`${fn}(`);
      }
    }
  });

  it('emits calls that glslangValidator accepts in GLSL ES 1.00 and 3.00', () => {
    for (const k of KINDS) {
      const uniforms = k.params.map((p) => `uniform ${p.type === 'vec3' ? 'vec3' : 'float'} u_${p.name};`).join('\n');
      const lib = k.lib.map(libSource).join('\n');
      const call = k.glsl('p', Object.fromEntries(k.params.map((p) => [p.name, `u_${p.name}`])));
      const body = `${uniforms}\n${lib}\nfloat sg_eval(vec3 p) { return ${call}; }\n`;
      expect(
        glslangErrors(
          `#version 100\nprecision highp float;\n${body}void main() { gl_FragColor = vec4(sg_eval(vec3(0.1))); }\n`,
        ),
        k.id,
      ).toBeNull();
      expect(
        glslangErrors(
          `#version 300 es\nprecision highp float;\nout vec4 o;\n${body}void main() { o = vec4(sg_eval(vec3(0.1))); }\n`,
        ),
        k.id,
      ).toBeNull();
    }
  });
});

/** [kind, param overrides, point, expected distance]. */
const KNOWN: [string, Args, Vec3, number][] = [
  ['sdf.sphere', {}, [2, 0, 0], 1.35],
  ['sdf.sphere', {}, [0, 0, 0], -0.65],
  ['sdf.box', {}, [1, 1, 0], Math.SQRT1_2],
  ['sdf.box', {}, [0, 0, 0], -0.5],
  ['sdf.roundBox', {}, [1, 0, 0], 0.5],
  ['sdf.roundBox', {}, [0, 0, 0], -0.5],
  ['sdf.roundBox', {}, [1, 1, 1], 0.6 * Math.sqrt(3) - 0.1],
  ['sdf.roundBox', { radius: 5 }, [1, 1, 1], Math.sqrt(3) - 0.5],
  ['sdf.boxFrame', {}, [0, 0, 0], 0.45 * Math.SQRT2],
  ['sdf.boxFrame', {}, [1, 0, 0], Math.sqrt(0.25 + 0.45 * 0.45)],
  ['sdf.boxFrame', {}, [0.5, 0.5, 0.2], 0],
  ['sdf.boxFrame', {}, [0.475, 0.475, 0], -0.025],
  ['sdf.boxFrame', {}, [0.6, 0.6, 0.6], 0.1 * Math.sqrt(3)],
  ['sdf.torus', {}, [0.5, 0, 0], -0.2],
  ['sdf.torus', {}, [0, 0, -1], 0.3],
  ['sdf.torus', {}, [0, 0, 0], 0.3],
  ['sdf.torus', {}, [0, 1, 0], Math.hypot(0.5, 1) - 0.2],
  ['sdf.cappedTorus', {}, [0, 0.5, 0], -0.1],
  ['sdf.cappedTorus', {}, [0, -0.5, 0], 0.4],
  ['sdf.cappedTorus', {}, [0, 0, 0], 0.4],
  ['sdf.cappedTorus', { angle: 180 }, [0, -0.5, 0], -0.1],
  ['sdf.cappedTorus', { angle: 90 }, [-0.5, -0.5, 0], 0.5 - 0.1],
  ['sdf.link', {}, [0.3, 0, 0], -0.1],
  ['sdf.link', {}, [0, -0.6, 0], -0.1],
  ['sdf.link', {}, [0, 0, 0], 0.2],
  ['sdf.link', {}, [0, 0.2, 1], Math.hypot(0.3, 1) - 0.1],
  ['sdf.cylinder', {}, [2, 5, 0], 1.5],
  ['sdf.cylinder', {}, [0, -7, 0], -0.5],
  ['sdf.cappedCylinder', {}, [0, 1, 0], 0.5],
  ['sdf.cappedCylinder', {}, [1, 1, 0], Math.SQRT1_2],
  ['sdf.cappedCylinder', {}, [0, 0, 0], -0.5],
  ['sdf.roundedCylinder', {}, [0, 1, 0], 0.5],
  ['sdf.roundedCylinder', {}, [0, 0, -1], 0.5],
  ['sdf.roundedCylinder', {}, [1, 1, 0], 0.6 * Math.SQRT2 - 0.1],
  ['sdf.roundedCylinder', {}, [0, 0, 0], -0.5],
  ['sdf.cone', {}, [0, 1, 0], 1],
  ['sdf.cone', {}, [0, -2, 0], 1],
  ['sdf.cone', {}, [Math.tan(Math.PI / 6) / 2, -0.5, 0], 0],
  [
    'sdf.cone',
    {},
    [Math.tan(Math.PI / 6) / 2 + 0.1 * Math.cos(Math.PI / 6), -0.5 + 0.1 * Math.sin(Math.PI / 6), 0],
    0.1,
  ],
  ['sdf.cone', {}, [0, -0.5, 0], -0.25],
  ['sdf.cappedCone', {}, [0, 1, 0], 0.5],
  ['sdf.cappedCone', {}, [0, -1, 0], 0.5],
  ['sdf.cappedCone', {}, [0, 0, 0], -0.35 / Math.hypot(0.3, 1)],
  ['sdf.cappedCone', { bottomRadius: 0.3, topRadius: 0.3 }, [1, 0, 0], 0.7],
  ['sdf.roundCone', {}, [0, -1, 0], 0.6],
  ['sdf.roundCone', {}, [0, 2, 0], 0.85],
  ['sdf.roundCone', {}, [0, 0, 0], -0.4],
  ['sdf.roundCone', { bottomRadius: 2 }, [0, 3, 0], 1],
  ['sdf.roundCone', { topRadius: 2 }, [0, -3, 0], 2],
  ['sdf.capsule', {}, [1, 0, 0], 0.75],
  ['sdf.capsule', {}, [0, 1, 0], 0.25],
  ['sdf.capsule', { a: [0, 0, 0], b: [0, 0, 0] }, [1, 0, 0], 0.75],
  ['sdf.capsule', { a: [1, 1, 1], b: [2, 1, 1] }, [1.5, 1, 0], 0.75],
  ['sdf.plane', {}, [3, 2, -1], 2],
  ['sdf.plane', { normal: [0, 2, 0], offset: 0.5 }, [0, 1.5, 0], 1],
  ['sdf.plane', { normal: [0, 2, 0], offset: 0.5 }, [3, 0, 0], -0.5],
  ['sdf.plane', { normal: [1, 1, 0] }, [1, 1, 0], Math.SQRT2],
  ['sdf.plane', { normal: [0, 0, 0], offset: 0.5 }, [1, 1, 0], -0.5],
  ['sdf.hexPrism', {}, [0, 1, 0], 0.5],
  ['sdf.hexPrism', {}, [0, 0, 1], 0.5],
  ['sdf.hexPrism', {}, [1, 0, 0], 1 - 1 / Math.sqrt(3)],
  ['sdf.hexPrism', {}, [0, 0, 0], -0.5],
  ['sdf.triPrism', {}, [0, -1, 0], 0.75],
  ['sdf.triPrism', {}, [0, 0, 2], 1.5],
  ['sdf.triPrism', {}, [0, 0, 0], -0.25],
  ['sdf.octahedron', {}, [1, 0, 0], 0.5],
  ['sdf.octahedron', {}, [0.5, 0.5, 0.5], 1 / Math.sqrt(3)],
  ['sdf.octahedron', {}, [1, 1, 0], 0.75 * Math.SQRT2],
  ['sdf.octahedron', {}, [0, 0, 0], -0.5 / Math.sqrt(3)],
  ['sdf.pyramid', {}, [0, 2, 0], 1],
  ['sdf.pyramid', {}, [0, -1, 0], 1],
  ['sdf.pyramid', {}, [0, 0, 0], 0],
  ['sdf.pyramid', {}, [1, 0, 1], Math.SQRT1_2],
  ['sdf.pyramid', { base: 2, height: 2 }, [2, 0, 2], Math.SQRT2],
  ['sdf.pyramid', { base: 2, height: 2 }, [0, 3, 0], 1],
  ['sdf.ellipsoid', {}, [1, 0, 0], 0.4],
  ['sdf.ellipsoid', {}, [0, 1, 0], 0.6],
  ['sdf.ellipsoid', {}, [0, 0, 0], -0.3],
  ['sdf.solidAngle', {}, [0, 2, 0], 1],
  ['sdf.solidAngle', {}, [0, 0, 0], 0],
  ['sdf.solidAngle', {}, [0, 0.5, 0], -0.25],
  ['sdf.solidAngle', {}, [0, -1, 0], 1],
  ['sdf.solidAngle', { angle: 180 }, [0, -2, 0], 1],
];

describe('known distances', () => {
  it.each(KNOWN)('%s %j at %j is %d', (id, over, p, expected) => {
    const k = kind(id);
    expect(k.cpu(p, { ...defaults(k), ...over })).toBeCloseTo(expected, 6);
  });

  it('covers every kind', () => {
    for (const k of KINDS)
      expect(
        KNOWN.some(([id]) => id === k.id),
        k.id,
      ).toBe(true);
  });
});

describe.each(KINDS.map((k) => [k.id, k] as const))('%s', (_id, k) => {
  const sets = argSets(k, 8, k.id.length * 7919);
  const f = (a: Args) => (p: Vec3) => k.cpu(p, a);

  it(UNBOUNDED.includes(k.id) ? 'is unbounded' : 'has a bounding sphere that encloses its surface', () => {
    for (const [i, a] of sets.entries()) {
      const b = k.bounds(a);
      if (UNBOUNDED.includes(k.id)) {
        expect(b).toBeNull();
        continue;
      }
      expect(b, k.id).not.toBeNull();
      const pts = surfacePoints(f(a), b!.center, 3 * b!.radius + 0.1, rng(i + 1));
      expect(pts.length, `${k.id} ${JSON.stringify(a)}`).toBeGreaterThan(10);
      for (const s of pts) {
        expect(Math.abs(k.cpu(s, a)), 'continuous across the surface').toBeLessThan(1e-6);
        expect(length(sub(s, b!.center)), `${k.id} ${JSON.stringify(a)} ${s}`).toBeLessThanOrEqual(
          b!.radius * (1 + 1e-9) + 1e-9,
        );
      }
    }
  });

  it('changes no faster than its Lipschitz bound', () => {
    for (const [i, a] of sets.entries()) {
      const L = k.lipschitz(a);
      expect(L).toBeGreaterThanOrEqual(1);
      if (k.exact) expect(L).toBe(1);
      const r = rng(100 + i);
      const reg = region(k.bounds(a));
      for (let n = 0; n < 400; n++) {
        const p = randomPoint(reg, r);
        expect(length(gradient(f(a), p)), `${k.id} ${JSON.stringify(a)} at ${p}`).toBeLessThanOrEqual(L + 1e-3);
      }
    }
  });

  it('never overestimates the distance to its surface (|f| / L <= distance to sampled surface points)', () => {
    for (const [i, a] of sets.entries()) {
      const b = k.bounds(a);
      const reg = region(b);
      const pts = surfacePoints(f(a), reg.center, 2 * reg.radius, rng(200 + i), 200);
      const L = k.lipschitz(a);
      const r = rng(300 + i);
      for (let n = 0; n < 200; n++) {
        const p = randomPoint(reg, r);
        const nearest = Math.min(...pts.map((s) => length(sub(p, s))));
        expect(Math.abs(k.cpu(p, a)) / L, `${k.id} ${JSON.stringify(a)} at ${p}`).toBeLessThanOrEqual(nearest + 1e-6);
      }
    }
  });

  if (k.exact) {
    it('is an exact distance: unit gradient almost everywhere, and one step along it lands on the surface', () => {
      for (const [i, a] of sets.entries()) {
        const r = rng(400 + i);
        const reg = region(k.bounds(a));
        let unit = 0;
        const N = 400;
        for (let n = 0; n < N; n++) {
          const p = randomPoint(reg, r);
          const g = gradient(f(a), p);
          if (Math.abs(length(g) - 1) > 1e-5) continue;
          unit++;
          const d = k.cpu(p, a);
          if (d < 0 && !exactInside(k.id, a)) continue;
          const onSurface = sub(p, scale(g, d / dot(g, g)));
          expect(Math.abs(k.cpu(onSurface, a)), `${k.id} ${JSON.stringify(a)} from ${p}`).toBeLessThan(
            1e-6 * (1 + Math.abs(d)),
          );
        }
        expect(unit / N, `${k.id} ${JSON.stringify(a)}`).toBeGreaterThan(0.97);
      }
    });
  }
});

describe('ellipsoid Lipschitz bound', () => {
  const k = kind('sdf.ellipsoid');
  it('holds, and is nearly reached, far out just off the long axis', () => {
    for (const radii of [
      [1, 0.5, 0.5],
      [1, 0.1, 0.1],
      [0.2, 1, 0.5],
      [0.05, 0.05, 1],
    ] as Vec3[]) {
      const L = k.lipschitz({ radii });
      const long = radii.indexOf(Math.max(...radii));
      const short = radii.indexOf(Math.min(...radii));
      let worst = 0;
      for (let i = 0; i <= 20000; i++) {
        const phi = (i / 20000) * 0.5;
        const p: Vec3 = [0, 0, 0];
        p[long] = 1000 * Math.cos(phi);
        p[short] = 1000 * Math.sin(phi);
        worst = Math.max(worst, length(gradient((q) => k.cpu(q, { radii }), p, 1e-4)));
      }
      expect(worst, `${radii}`).toBeLessThanOrEqual(L);
      expect(L - worst, `${radii}`).toBeLessThan(2);
    }
  });
});
