import { describe, expect, it } from 'vitest';
import type { Vec3 } from '@sdfgraph/graph';
import { encodeParam } from '../../ir/encode.js';
import { collectLibrary, librarySource } from '../../emit/library.js';
import { glslangErrors } from '../../../testing/glslang.js';
import type { KindDef, ValueDef } from '../types.js';
import { valueKinds } from './index.js';

const values = valueKinds.filter((k): k is KindDef & ValueDef => k.role === 'value');
const get = (id: string) =>
  values.find((k) => k.id === `value.${id}`) ??
  (() => {
    throw new Error(id);
  })();
const ctx = { time: 2.5 };
const ev = (id: string, a: Record<string, number | Vec3>) => get(id).cpu(a, ctx);

describe('value kinds', () => {
  it('has the float and vector kinds, number and time', () => {
    expect(values.map((k) => k.id.slice(6)).sort()).toEqual(
      [
        'number',
        'time',
        'add',
        'subtract',
        'multiply',
        'sin',
        'mix',
        'remap',
        'vec3',
        'color',
        'addVec3',
        'subtractVec3',
        'multiplyVec3',
        'scaleVec3',
        'mixVec3',
        'mixColor',
      ].sort(),
    );
    expect(get('time').glsl({ speed: 's' })).toBe('(sg_time * s)');
    expect(ev('time', { speed: 2 })).toBe(5);
    expect(ev('number', { value: 3 })).toBe(3);
  });

  it('computes known values', () => {
    expect(ev('add', { a: 2, b: 3 })).toBe(5);
    expect(ev('subtract', { a: 2, b: 3 })).toBe(-1);
    expect(ev('multiply', { a: 2, b: 3 })).toBe(6);
    expect(ev('sin', { x: 1, frequency: Math.PI / 2, amplitude: 3, phase: 0 })).toBeCloseTo(3, 8);
    expect(ev('sin', { x: 0, frequency: 1, amplitude: 2, phase: Math.PI / 6 })).toBeCloseTo(1, 8);
    expect(ev('mix', { a: 2, b: 4, t: 0.25 })).toBe(2.5);
    expect(ev('remap', { x: 5, inMin: 0, inMax: 10, outMin: -1, outMax: 1 })).toBe(0);
    expect(ev('remap', { x: 15, inMin: 0, inMax: 10, outMin: 0, outMax: 1 })).toBe(1.5); // not clamped
    expect(ev('vec3', { x: 1, y: 2, z: 3 })).toEqual([1, 2, 3]);
    expect(ev('color', { color: [0.1, 0.2, 0.3] })).toEqual([0.1, 0.2, 0.3]);
    expect(ev('addVec3', { a: [1, 2, 3], b: [1, 1, 1] })).toEqual([2, 3, 4]);
    expect(ev('subtractVec3', { a: [1, 2, 3], b: [1, 1, 1] })).toEqual([0, 1, 2]);
    expect(ev('multiplyVec3', { a: [1, 2, 3], b: [2, 2, -1] })).toEqual([2, 4, -3]);
    expect(ev('scaleVec3', { v: [1, 2, 3], s: 2 })).toEqual([2, 4, 6]);
    expect(ev('mixVec3', { a: [0, 0, 0], b: [2, 4, 8], t: 0.5 })).toEqual([1, 2, 4]);
    expect(ev('mixColor', { a: [0, 0, 0], b: [1, 0.5, 0], t: 0.5 })).toEqual([0.5, 0.25, 0]);
  });

  it('outputs what each kind declares, and its params are all drivable', () => {
    for (const k of values) {
      const a = Object.fromEntries(k.params.map((p) => [p.name, encodeParam(p, p.default)]));
      const v = k.cpu(a, ctx);
      expect(Array.isArray(v), k.id).toBe(k.output !== 'float');
      for (const p of k.params) expect(['float', 'vec3', 'color'], `${k.id}.${p.name}`).toContain(p.type);
    }
  });

  for (const version of ['100', '300'] as const) {
    it(`emits GLSL ES ${version} of the declared type that glslangValidator accepts`, () => {
      const uniforms: string[] = ['uniform float sg_time;'];
      const body: string[] = [];
      values.forEach((k, i) => {
        const ga: Record<string, string> = {};
        for (const p of k.params) {
          const name = `u${i}_${p.name}`;
          uniforms.push(`uniform ${p.type === 'float' ? 'float' : 'vec3'} ${name};`);
          ga[p.name] = name;
        }
        // declaring with the output type makes glslang check the expression's type
        body.push(
          `  ${k.output === 'float' ? 'float' : 'vec3'} v${i} = ${k.glsl(ga)};`,
          `  s += ${k.output === 'float' ? `v${i}` : `v${i}.x + v${i}.y + v${i}.z`};`,
        );
      });
      const lib = librarySource(collectLibrary(values.flatMap((k) => k.lib)));
      const head =
        version === '100'
          ? '#version 100\nprecision highp float;\n'
          : '#version 300 es\nprecision highp float;\nout vec4 o;\n';
      const out = version === '100' ? 'gl_FragColor' : 'o';
      expect(
        glslangErrors(
          `${head}${uniforms.join('\n')}\n${lib}\nvoid main() {\n  float s = 0.0;\n${body.join('\n')}\n  ${out} = vec4(s);\n}\n`,
        ),
      ).toBeNull();
    });
  }
});
