import { describe, expect, it } from 'vitest';
import { resolveConditionals } from './conditionals.js';

const M = new Map<string, number | null>([
  ['SG_A', 1],
  ['SG_B', 0],
  ['SG_N', 2],
  ['SG_OFF', null],
]);
const run = (text: string) => resolveConditionals(text, M);

describe('resolveConditionals', () => {
  it('keeps the branch the macros choose and drops the directives', () => {
    expect(run('a\n#if SG_A\nb\n#else\nc\n#endif\nd')).toBe('a\nb\nd');
    expect(run('#if SG_B\nb\n#elif SG_N == 2\nn\n#else\nc\n#endif')).toBe('n');
    expect(run('#if SG_B\nb\n#elif SG_N == 3\nn\n#else\nc\n#endif')).toBe('c');
    expect(run('#ifdef SG_OFF\nx\n#endif\n#ifndef SG_OFF\ny\n#endif\n#ifdef SG_B\nz\n#endif')).toBe('y\nz');
  });

  it('evaluates C expressions', () => {
    expect(run('#if SG_A && !SG_B && (SG_N > 1 || SG_B)\nyes\n#endif')).toBe('yes');
    expect(run('#if SG_N != 0 && SG_N - 2\nno\n#endif')).toBe('');
    expect(run('#if defined(SG_A) && !defined SG_OFF\nyes\n#endif')).toBe('yes');
    // An undefined macro reads as 0.
    expect(run('#if SG_OFF\nno\n#endif')).toBe('');
  });

  it('resolves nested conditionals only inside the branch taken', () => {
    expect(run('#if SG_A\n#if SG_B\nx\n#else\ny\n#endif\n#else\n#if SG_A\nz\n#endif\n#endif')).toBe('y');
  });

  it('leaves conditionals on macros it does not know to the GLSL preprocessor', () => {
    const text = '#ifdef SG_COUNT_PRIMITIVES\n#if SG_A\np\n#endif\n#else\nq\n#endif';
    expect(run(text)).toBe('#ifdef SG_COUNT_PRIMITIVES\np\n#else\nq\n#endif');
    // Inside a branch that is left out, unknown conditionals go too.
    expect(run('#if SG_B\n#ifdef SG_X\nx\n#endif\n#endif\nr')).toBe('r');
  });

  it('refuses unbalanced conditionals', () => {
    expect(() => run('#if SG_A\nx')).toThrow(/without #endif/);
    expect(() => run('x\n#endif')).toThrow(/#endif without #if at line 2/);
    expect(() => run('#if SG_B\n#elif SG_X\n#endif')).toThrow(/unknown macro at line 2/);
  });
});
