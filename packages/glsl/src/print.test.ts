import { execFileSync } from 'node:child_process';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { checkCustomFunction, printCustomFunction, type CheckedFunction } from './index.js';
import { CORPUS, SIGNATURE } from './testing/corpus.js';

const dir = mkdtempSync(join(tmpdir(), 'sdfgraph-custom-'));

/** glslangValidator's complaint about a fragment shader, or null when it accepts it. */
function glslang(code: string, name: string): string | null {
  const file = join(dir, `${name}.frag`);
  writeFileSync(file, code);
  try {
    execFileSync('glslangValidator', [file], { stdio: 'pipe' });
    return null;
  } catch (e) {
    return (e as { stdout?: Buffer }).stdout?.toString() ?? String(e);
  }
}

/** The printed function in a small shader of either WebGL version, with two shape functions and a caller. */
function shader(fnText: string, version: '100' | '300'): string {
  const shapes = 'float sg_shape0(vec3 q) { return length(q) - 1.0; }\nfloat sg_shape1(vec3 q) { return q.y; }\n';
  const call = 'float d = sg_custom0(vec3(0.1, 0.2, 0.3), 0.5, vec3(1.0, 0.2, 0.1));';
  return version === '100'
    ? `#version 100\nprecision highp float;\n${shapes}${fnText}\nvoid main() { ${call} gl_FragColor = vec4(d); }\n`
    : `#version 300 es\nprecision highp float;\nout vec4 sg_out;\n${shapes}${fnText}\nvoid main() { ${call} sg_out = vec4(d); }\n`;
}

function checked(code: string): CheckedFunction {
  const r = checkCustomFunction(code, SIGNATURE);
  if (!r.ok) throw new Error(JSON.stringify(r.errors));
  return r.fn;
}

const print = (fn: CheckedFunction) =>
  printCustomFunction(fn, { name: 'sg_custom0', shapeNames: ['sg_shape0', 'sg_shape1'] });

describe('printCustomFunction', () => {
  it.each(Object.keys(CORPUS))('%s: glslangValidator accepts it in GLSL ES 1.00 and 3.00', (name) => {
    const text = print(checked(CORPUS[name]!));
    expect(glslang(shader(text, '100'), `${name}-100`)).toBeNull();
    expect(glslang(shader(text, '300'), `${name}-300`)).toBeNull();
  });

  it('renames the function and the shape calls, passes params as arguments and drops comments', () => {
    const code =
      '// mine\nfloat f(vec3 q) {\n  /* tint */ float s = a(q - tint) ; // x\n  return min(s, b(q)) - radius;\n}';
    expect(print(checked(code))).toBe(
      [
        'float sg_custom0(vec3 q, float radius, vec3 tint) {',
        '  float s = sg_shape0(q - tint);',
        '  return min(s, sg_shape1(q)) - radius;',
        '}',
      ].join('\n'),
    );
  });

  it('keeps the meaning of the operators: parentheses where precedence needs them, a space in - -x', () => {
    const code =
      'float f(vec3 p) {\n  float x = -(p.x - (p.y - p.z)) * (1.0 + 2.0) / -(-p.x);\n  return x < 0.0 == (p.y > 1.0) ? -x : x;\n}';
    expect(print(checked(code))).toBe(
      [
        'float sg_custom0(vec3 p, float radius, vec3 tint) {',
        '  float x = -(p.x - (p.y - p.z)) * (1.0 + 2.0) / - -p.x;',
        '  return x < 0.0 == p.y > 1.0 ? -x : x;',
        '}',
      ].join('\n'),
    );
  });

  it('writes loops in their normal form and else-if chains flat', () => {
    expect(print(checked(CORPUS.countDown!))).toContain('for (int i = 10; i >= 0; i -= 2) {');
    expect(print(checked(CORPUS.chain!))).toBe(
      [
        'float sg_custom0(vec3 p, float radius, vec3 tint) {',
        '  if (p.x > 0.0) {',
        '    return 1.0;',
        '  } else if (p.y > 0.0) {',
        '    return 2.0;',
        '  } else {',
        '    return 3.0;',
        '  }',
        '}',
      ].join('\n'),
    );
  });
});
