import { describe, expect, it } from 'vitest';
import { SceneWriter } from './writer.js';

const overflow = (): never => {
  throw new Error('too many lines');
};
const texts = (lines: { text: string }[]) => lines.map((l) => l.text);

describe('SceneWriter', () => {
  it('numbers the names of every function of one compile from one counter', () => {
    const scene = new SceneWriter(100, overflow);
    const a = scene.begin<string>();
    expect([a.fresh('d'), a.fresh('p'), scene.fresh('m')]).toEqual(['sg_d0', 'sg_p1', 'sg_m2']);
    expect(scene.begin<string>().fresh('d')).toBe('sg_d3');
    // A new compile starts again at 0: the same graph always yields the same names.
    expect(new SceneWriter(100, overflow).fresh('d')).toBe('sg_d0');
  });

  it('calls overflow on the line past the budget, counting body lines of all functions', () => {
    const scene = new SceneWriter(3, overflow);
    const a = scene.begin<string>();
    a.line('float x = 1.0;', null);
    a.line('float y = 2.0;', null);
    // Declarations at the top do not count (they are one per value, not per point).
    a.declare('float v = 0.5;', null);
    const b = scene.begin<string>();
    b.line('float z = 3.0;', null);
    expect(() => b.line('float w = 4.0;', null)).toThrow('too many lines');
  });
});

describe('FunctionWriter', () => {
  it('writes the header, the declarations, the body at its indentation, the return and the closing brace', () => {
    const f = new SceneWriter(100, overflow).begin<string>();
    f.line('float d = 1e10;', 'u');
    f.block('if (p.x < d) {', 'u', () => {
      f.line('d = p.x;', 's');
      f.indented(() => f.line('d += 1.0;', 's'));
    });
    f.declare('vec4 m = vec4(1.0);', 'mat');
    const lines = f.finish('float sdScene(vec3 p) {', 'd');
    expect(texts(lines)).toEqual([
      'float sdScene(vec3 p) {',
      '  vec4 m = vec4(1.0);',
      '  float d = 1e10;',
      '  if (p.x < d) {',
      '    d = p.x;',
      '      d += 1.0;',
      '  }',
      '  return d;',
      '}',
    ]);
    expect(lines.map((l) => l.node)).toEqual([null, 'mat', 'u', 'u', 's', 's', 'u', null, null]);
    expect(f.finish('vec4 g() {', 'vec4(0.0)', 'plane').at(-2)).toEqual({ text: '  return vec4(0.0);', node: 'plane' });
  });

  it('remembers values in the scope they were made in and the scopes it opens, and forgets them after', () => {
    const f = new SceneWriter(100, overflow).begin<string>();
    f.remember('outer', 'sg_a');
    f.scope(() => {
      f.remember('inner', 'sg_b');
      expect([f.recall('outer'), f.recall('inner')]).toEqual(['sg_a', 'sg_b']);
      f.scope(() => {
        // An inner scope may shadow a name without touching the outer one.
        f.remember('outer', 'sg_c');
        expect(f.recall('outer')).toBe('sg_c');
      });
      expect(f.recall('outer')).toBe('sg_a');
    });
    expect([f.recall('outer'), f.recall('inner')]).toEqual(['sg_a', undefined]);
  });
});
