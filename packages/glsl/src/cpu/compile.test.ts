import { describe, expect, it } from 'vitest';
import { checkCustomFunction, compileCustomCpu, type CheckedFunction, type Vec3 } from '../index.js';
import { CORPUS, SIGNATURE } from '../testing/corpus.js';

function checked(code: string): CheckedFunction {
  const r = checkCustomFunction(code, SIGNATURE);
  if (!r.ok) throw new Error(JSON.stringify(r.errors));
  return r.fn;
}

const unitSphere = (q: Vec3) => Math.hypot(q[0], q[1], q[2]) - 1;
const ground = (q: Vec3) => q[1];
const params = { radius: 0.5, tint: [0.5, 0.5, 0.5] as Vec3 };
const run = (name: string, p: Vec3, args: Record<string, number | Vec3> = params) =>
  compileCustomCpu(checked(CORPUS[name]!))(p, args, [unitSphere, ground]);

describe('compileCustomCpu computes what the GLSL computes (values worked out by hand)', () => {
  it('sphere: length(p) - radius', () => {
    expect(run('sphere', [1, 2, 2])).toBe(2.5);
  });

  it('box (Quilez sdBox): outside and inside', () => {
    expect(run('box', [1, 2, 0])).toBeCloseTo(Math.sqrt(0.5 ** 2 + 1.5 ** 2), 12);
    expect(run('box', [0.1, 0, 0])).toBeCloseTo(-0.4, 12);
  });

  it('gyroid: |dot(sin(q), cos(q.yzx))| / 4 - 0.05 at q = 4p', () => {
    // sin .4 cos .8 + sin .8 cos 1.2 + sin 1.2 cos .4, by a separate calculation
    expect(run('gyroid', [0.1, 0.2, 0.3])).toBeCloseTo(0.29742869026457935, 12);
  });

  it('a fold loop with continue at i = 1 and break at i = 6: four folds, s = 1/32', () => {
    // p = (1,2,3) -> (.5,1.5,2.5) -> skip -> (0,1,2) -> (-.5,.5,1.5) -> (0,0,1) -> (-.5,-.5,.5)
    expect(run('folds', [1, 2, 3])).toBeCloseTo((Math.sqrt(0.75) - 0.3) / 32, 14);
  });

  it('loops counting down by 2 and up by 3', () => {
    expect(run('countDown', [0, 0, 0])).toBe(10 + 8 + 6 + 4 + 2 + 0 - 4);
  });

  it('matrices: column-major constructors, mat * vec, vec * mat, column writes, matrixCompMult', () => {
    expect(run('matrices', [1, 2, 3])).toBeCloseTo(103.29425538604202, 10);
  });

  it('int division truncates, && binds tighter than ^^, which binds tighter than ||', () => {
    expect(run('logic', [0, 0, 0])).toBe(4);
    const f = compileCustomCpu(
      checked('float f(vec3 p) {\n  int k = -7 / 2;\n  return float(k) + float(int(-2.7));\n}'),
    );
    expect(f([0, 0, 0], params, [])).toBe(-3 - 2);
  });

  it('shape inputs are called in signature order', () => {
    const tint: Vec3 = [1, 0, 0];
    expect(run('shapes', [0, 0, 0], { radius: 0.5, tint })).toBe(0 - 0.25);
  });

  it('if / else if / else', () => {
    expect([run('chain', [1, 0, 0]), run('chain', [-1, 1, 0]), run('chain', [-1, -1, 0])]).toEqual([1, 2, 3]);
  });

  it('swizzles: reads, a swizzled write of a swizzle, rgba and stpq names', () => {
    // c = (1,3,2,1); c.xz = c.zx -> (2,3,1,1); s = c.rg + c.st = (4,6); 6 * 2 + 1 - 1
    expect(run('swizzles', [1, 2, 3])).toBe(12);
  });

  it('the geometric and common built-ins', () => {
    expect(run('builtins', [1, 2, 3])).toBeCloseTo(61.62714009579902, 10);
  });

  it('a union over a loop of spheres', () => {
    expect(run('clampedLoop', [1, 0, 0])).toBeCloseTo(-0.2, 14);
  });

  it('values do not leak between calls or alias: a call writes its own copy of p', () => {
    const f = compileCustomCpu(checked('float f(vec3 p) {\n  vec3 q = p;\n  p.x = 5.0;\n  return q.x + p.x;\n}'));
    const p: Vec3 = [1, 0, 0];
    expect([f(p, params, []), f(p, params, []), p[0]]).toEqual([6, 6, 1]);
  });
});

describe('the step budget', () => {
  const heavy = checked(
    [
      'float f(vec3 p) {',
      '  float d = 0.0;',
      '  for (int i = 0; i < 1000; i++) {',
      ...Array(8).fill('    d += 0.001;'),
      '  }',
      '  return d;',
      '}',
    ].join('\n'),
  );

  it('the checker counts the worst case, the interpreter runs exactly that many statements', () => {
    expect(heavy.maxSteps).toBe(1 + 1 + 1000 * 9 + 1);
    expect(compileCustomCpu(heavy, { budget: heavy.maxSteps })([0, 0, 0], params, [])).toBeCloseTo(8, 9);
    expect(compileCustomCpu(heavy, { budget: heavy.maxSteps - 1 })([0, 0, 0], params, [])).toBeNaN();
  });

  it('a call over its budget gives NaN at once, and the next call starts afresh', () => {
    const f = compileCustomCpu(heavy, { budget: 500 });
    const start = performance.now();
    for (let i = 0; i < 1000; i++) expect(f([0, 0, 0], params, [])).toBeNaN();
    // 1000 calls of 500 steps each: far under a second even on a loaded machine.
    expect(performance.now() - start).toBeLessThan(1000);
    expect(compileCustomCpu(checked(CORPUS.sphere!), { budget: 1 })([3, 0, 0], params, [])).toBe(2.5);
  });
});
