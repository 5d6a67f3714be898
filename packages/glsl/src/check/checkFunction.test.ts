import { describe, expect, it } from 'vitest';
import { checkCustomFunction } from '../index.js';
import { countIterations } from './checkFor.js';
import type { CustomSignature } from '../types.js';

const SIG: CustomSignature = {
  params: [
    { name: 'radius', type: 'float' },
    { name: 'tint', type: 'vec3' },
  ],
  shapes: ['a'],
};
const body = (...lines: string[]) => ['float f(vec3 p) {', ...lines.map((l) => '  ' + l), '}'].join('\n');

describe('checkCustomFunction accepts', () => {
  const accepted: [string, string][] = [
    ['a sphere', body('return length(p) - radius;')],
    [
      'a box (Quilez)',
      body('vec3 d = abs(p) - vec3(0.5);', 'return length(max(d, 0.0)) + min(max(d.x, max(d.y, d.z)), 0.0);'),
    ],
    ['a gyroid', body('vec3 q = p * 4.0;', 'return abs(dot(sin(q), cos(q.yzx))) / 4.0 - 0.05;')],
    [
      'a fold loop with break and continue',
      body(
        'float s = 1.0;',
        'for (int i = 0; i < 8; i++) {',
        '  if (i == 6) break;',
        '  if (i == 1) continue;',
        '  p = abs(p) - 0.5;',
        '  s *= 0.5;',
        '}',
        'return (length(p) - 0.3) * s;',
      ),
    ],
    [
      'counting down and by steps',
      body(
        'float t = 0.0;',
        'for (int i = 10; i >= 0; i -= 2) { t += float(i); }',
        'for (int j = 0; j <= 9; j += 3) { t -= 1.0; }',
        'return t;',
      ),
    ],
    [
      'matrices and swizzle writes',
      body(
        'mat2 r = mat2(cos(1.0), sin(1.0), -sin(1.0), cos(1.0));',
        'p.xz = r * p.xz;',
        'mat3 m = mat3(1.0);',
        'p = m * p;',
        'p.y = p * m * vec3(0.0, 1.0, 0.0) == p ? 1.0 : 0.0;',
        'return p[1] + m[2].z;',
      ),
    ],
    [
      'const, int, bool and the ternary',
      body(
        'const float k = 2.0;',
        'int n = 3 * 2 / 4 - -1;',
        'bool far = length(p) > k && !(n == 1) || false ^^ true;',
        'return far ? float(n) : -k;',
      ),
    ],
    ['shape calls and params of both types', body('return min(a(p - tint), a(p + vec3(radius)));')],
    [
      'if / else if / else chains',
      body('if (p.x > 0.0) {', '  return 1.0;', '} else if (p.y > 0.0) {', '  return 2.0;', '} else', '  return 3.0;'),
    ],
    ['comments and an f suffix', '// a sphere\nfloat f(vec3 p) {\n  /* radius */\n  return length(p) - 1.0f;\n}'],
    ['another name for the point', 'float f(vec3 q) { return length(q) - radius; }'],
    [
      'every geometric built-in',
      body(
        'vec3 n = normalize(cross(p, vec3(0.0, 1.0, 0.0)) + faceforward(p, p, p) + reflect(p, n0()) + refract(p, p, 0.5));'.replace(
          'n0()',
          'vec3(0.0, 1.0, 0.0)',
        ),
        'return distance(n, p) + dot(n, p) + matrixCompMult(mat2(2.0), mat2(1.0))[1].y;',
      ),
    ],
  ];
  it.each(accepted)('%s', (_, code) => {
    const r = checkCustomFunction(code, SIG);
    expect(r.ok ? [] : r.errors).toEqual([]);
  });

  it('counts the worst-case steps of a body (one per statement, one per loop iteration)', () => {
    const r = checkCustomFunction(
      body('float s = 0.0;', 'for (int i = 0; i < 10; i++) { s += 1.0; if (s > 3.0) { s -= 1.0; } }', 'return s;'),
      SIG,
    );
    // declare 1 + for (1 + 10 iterations x (1 + assign 1 + if 1 + assign 1)) + return 1
    expect(r.ok && r.fn.maxSteps).toBe(1 + 1 + 10 * 4 + 1);
  });

  it('counts a loop of any length exactly, so a refusal names its own count', () => {
    expect(countIterations(0, '<', 10, 3)).toBe(4); // 0 3 6 9
    expect(countIterations(0, '<=', 9, 3)).toBe(4); // 0 3 6 9
    expect(countIterations(10, '>', 0, -4)).toBe(3); // 10 6 2
    expect(countIterations(10, '>=', 2, -4)).toBe(3); // 10 6 2
    expect(countIterations(5, '<', 5, 1)).toBe(0);
    expect(countIterations(0, '<', 1_000_000, 1)).toBe(1_000_000);
    expect(countIterations(0, '<', 10, -1)).toBe(Infinity);
  });
});

describe('checkCustomFunction refuses, with the message at its line', () => {
  const refused: [string, number, number, string][] = [
    [
      '#define R 1.0\nfloat f(vec3 p) { return 1.0; }',
      1,
      1,
      'Preprocessor directives (#define, #if, ...) are not allowed in a node body',
    ],
    [
      'float f(vec3 p) {\n  #ifdef X\n  return 1.0;\n}',
      2,
      3,
      'Preprocessor directives (#define, #if, ...) are not allowed in a node body',
    ],
    [
      'uniform float u;\nfloat f(vec3 p) { return u; }',
      1,
      1,
      'uniform is not allowed: declare a param of the node instead',
    ],
    [
      'float g = 1.0;\nfloat f(vec3 p) { return g; }',
      1,
      1,
      'Nothing may be declared outside f: move it inside the function (declare params of the node for inputs)',
    ],
    [
      'float f(vec3 p) { return 1.0; }\nvoid main() {}',
      2,
      1,
      'main is not allowed: the node body is the one function f',
    ],
    [
      'float g(float x) { return x; }\nfloat f(vec3 p) { return g(1.0); }',
      1,
      1,
      "Only one function, f, is allowed: move g's code into f",
    ],
    [
      'precision highp float;\nfloat f(vec3 p) { return 1.0; }',
      1,
      1,
      'Precision statements are not allowed: the scene shader sets precision',
    ],
    ['float f(vec3 p) { return 1.0; }\nfloat f(vec3 p) { return 2.0; }', 2, 1, 'f is defined twice'],
    [
      'float f(vec2 p) { return 1.0; }',
      1,
      1,
      'The function must be float f(vec3 p): one vec3 point in, a float distance out (params are visible by their names)',
    ],
    ['   ', 1, 1, 'Write the function float f(vec3 p) { ... return distance; }'],
    [
      body('while (true) {}', 'return 1.0;'),
      2,
      3,
      'while and do loops are not allowed: use a for loop with constant bounds, for (int i = 0; i < 10; i++)',
    ],
    [
      body('do { p.x += 1.0; } while (p.x < 2.0);', 'return 1.0;'),
      2,
      3,
      'while and do loops are not allowed: use a for loop with constant bounds, for (int i = 0; i < 10; i++)',
    ],
    [
      body('float sg_x = 1.0;', 'return sg_x;'),
      2,
      3,
      'Names starting with sg_ are reserved for sdfgraph: rename "sg_x"',
    ],
    [body('float filter = 1.0;', 'return filter;'), 2, 3, '"filter" is a GLSL keyword: choose another name'],
    [body('float length = 1.0;', 'return 1.0;'), 2, 3, '"length" is a GLSL built-in function: choose another name'],
    [body('return texture(t, p.xy).x;'), 2, 10, 'Texture lookups (texture) are not available in a node body'],
    [body('return dFdx(p.x);'), 2, 10, 'The built-in dFdx is not supported in a node body'],
    [body('return g(p);'), 2, 10, 'Unknown function "g" (shape inputs: a)'],
    [body('return f(p);'), 2, 10, 'f cannot call itself: GLSL has no recursion'],
    [body('return a(p.xy);'), 2, 10, 'The shape input a takes one vec3 point: a(p)'],
    [body('return 1.0 +;'), 2, 3, 'Syntax error near "return"'],
    ['float f(vec3 p) {\n  return 1.0;\n', 3, 1, 'Syntax error: the code ends too early (a missing } or ;?)'],
    [body('float d = length(p);'), 3, 1, 'f must end by returning the distance: return <float>;'],
    [body('if (p.x > 0.0) return 1.0;'), 3, 1, 'f must end by returning the distance: return <float>;'],
    [body('for (int i = 0; i < n; i++) {}', 'return 1.0;'), 2, 23, 'Unknown name "n"'],
    [
      body('for (int i = 0; i < 2000; i++) {}', 'return 1.0;'),
      2,
      3,
      'This loop runs 2,000 times; one loop may run at most 1,000 times',
    ],
    [
      body('for (int i = 0; i < 1000000; i++) { p += 1.0; }', 'return p.x;'),
      2,
      3,
      'This loop runs 1,000,000 times; one loop may run at most 1,000 times',
    ],
    [
      body('for (int i = 0; i < 10; i--) {}', 'return 1.0;'),
      2,
      3,
      'This loop never ends: its step moves the counter away from the limit',
    ],
    [
      body('for (int i = 0; i < 10; i++) {', '  i = 2;', '}', 'return 1.0;'),
      3,
      5,
      'The loop counter i cannot change inside its loop',
    ],
    [
      body('for (float x = 0.0; x < 1.0; x += 0.1) {}', 'return 1.0;'),
      2,
      8,
      'The loop counter must be an int. Write loops as for (int i = 0; i < 10; i++) with int literals for the start and the limit',
    ],
    [
      body(
        'for (int i = 0; i < 1000; i++) {',
        '  for (int j = 0; j < 1000; j++) {',
        '    p.x += 0.001;',
        '  }',
        '}',
        'return p.x;',
      ),
      2,
      3,
      'f can run 2,002,002 statements per point (loops multiply); at most 10,000 are allowed, since it runs for every pixel at every march step',
    ],
    [
      body('return 2 * length(p);'),
      2,
      12,
      'int * float is not defined: GLSL does not convert int to float by itself (write 2.0, not 2, or float(i))',
    ],
    [body('float d;', 'return d;'), 2, 3, 'Give d a starting value: float d = ...;'],
    [body('return q.x;'), 2, 10, 'Unknown name "q"'],
    [body('return p.xw.x;'), 2, 11, 'vec3 has no component .w'],
    [
      body('return p.xg.x;'),
      2,
      11,
      '.xg is not a swizzle: use 1 to 4 of x y z w (or r g b a, or s t p q), one set at a time',
    ],
    [body('p.xx = vec2(1.0);', 'return 1.0;'), 2, 4, '.xx repeats a component, so it cannot be assigned'],
    [body('return p[3];'), 2, 11, 'Index 3 is out of range for vec3 (0 to 2)'],
    [
      body('int i = 1;', 'return p[i];'),
      3,
      11,
      'Index with a constant int, as in v[1]; use a swizzle (v.y) where you can',
    ],
    [
      body('return clamp(p, 0.0);'),
      2,
      10,
      'clamp(vec3, float) does not exist: use clamp(genType x, genType lo, genType hi) or clamp(genType x, float lo, float hi)',
    ],
    [
      body('mat4 m = mat4(1.0);', 'return 1.0;'),
      2,
      3,
      'Locals can be float, int, bool, vec2, vec3, vec4, mat2, mat3; not mat4',
    ],
    [body('float x[2];', 'return 1.0;'), 2, 3, 'Arrays are not supported in a node body'],
    [body('struct S { float a; };', 'return 1.0;'), 2, 3, 'Structs are not supported in a node body'],
    [body('float radius = 2.0;', 'return radius;'), 2, 3, 'radius is already a param of the node'],
    [body('float x = 1.0;', 'if (true) { float x = 2.0; }', 'return x;'), 3, 15, 'x is already declared at line 2'],
    [
      body('float y = 1.0 + (p.x = 2.0);', 'return y;'),
      2,
      20,
      'An assignment must be a statement of its own (x = ...;), not part of an expression',
    ],
    [body('float y = p.x++;', 'return y;'), 2, 13, '++ must be a statement of its own (i++;)'],
    [body('return gl_FragCoord.x;'), 2, 10, 'Built-in variables such as gl_FragCoord are not available in a node body'],
    [body('if (p.x) return 1.0;', 'return 0.0;'), 2, 7, 'An if condition must be a bool, not float'],
    [body('break;', 'return 1.0;'), 2, 3, 'break is only allowed inside a for loop'],
    [body('return 1u;'), 2, 10, 'Unsigned integers (1u) are not supported: use int or float'],
    [body('return float(1 << 2);'), 2, 18, 'The operator << is not supported (no bitwise operators)'],
    [body('const float k = 1.0;', 'k = 2.0;', 'return k;'), 3, 3, 'k is const and cannot change'],
    [
      body('return vec3(1.0, 2.0, 3.0, 4.0).x;'),
      2,
      10,
      'vec3(...) has more arguments than it needs: argument 4 is unused',
    ],
    [body('return vec4(p).x;'), 2, 10, 'vec4(...) needs 4 components, these arguments give 3'],
    [
      body('float \u00e9 = 1.0;', 'return 1.0;'),
      2,
      9,
      'GLSL code cannot contain the character "\u00e9" (U+00E9) outside comments',
    ],
    [body('discard;'), 2, 3, 'discard is not allowed in a distance function'],
    [body('switch (1) { default: break; }', 'return 1.0;'), 2, 3, 'switch is not supported: use if / else'],
    [body('return p.x > 0.0 ? 1 : 0.0;'), 2, 10, 'The two sides of ?: must have one type, not int and float'],
    [body('return p;'), 2, 3, 'f returns a float distance, not vec3'],
    [
      body('return tint < p;'),
      2,
      15,
      '< compares two floats or two ints, not vec3 and vec3 (for vectors compare components)',
    ],
    [
      body('int i = 7 % 2;', 'return 1.0;'),
      2,
      13,
      '% is not available in GLSL ES 1.00 (WebGL 1): use mod(x, y) on floats',
    ],
    [
      body('return tanh(p.x);'),
      2,
      10,
      'tanh is GLSL ES 3.00 only; scenes also compile for WebGL 1 (GLSL ES 1.00), which lacks it',
    ],
    [
      body('const float r = length(p);', 'return r;'),
      2,
      3,
      'A const needs a constant value (literals, other consts and built-ins of them); drop const from r',
    ],
  ];
  it.each(refused)('%s', (code, line, column, message) => {
    const r = checkCustomFunction(code, SIG);
    expect(r.ok ? [] : r.errors[0]).toEqual({ line, column, message });
  });

  it('reports every bad statement, not only the first', () => {
    const r = checkCustomFunction(body('float c = q;', 'float b = 1;', 'return c + b;'), SIG);
    expect(r.ok ? [] : r.errors.map((e) => [e.line, e.message])).toEqual([
      [2, 'Unknown name "q"'],
      [3, 'b is a float but its value is an int'],
    ]);
  });

  it('refuses a body longer than the parser can check quickly, before parsing it', () => {
    const r = checkCustomFunction(body('return 1.0;') + '\n'.repeat(2000), SIG);
    expect(r.ok ? [] : r.errors).toEqual([
      { line: 1, column: 1, message: 'The code has 2033 characters; a node body may have at most 2000' },
    ]);
  });

  it('answers a code and signature it has seen with the same result (compiles check every definition again)', () => {
    const code = body('return length(p) - radius * 2.0;');
    const first = checkCustomFunction(code, SIG);
    expect(checkCustomFunction(code, { params: [...SIG.params], shapes: [...SIG.shapes] })).toBe(first);
    expect(checkCustomFunction(code, { params: SIG.params, shapes: [] })).not.toBe(first);
  });

  it('refuses params and shape inputs whose names cannot be GLSL names', () => {
    const r = checkCustomFunction(body('return 1.0;'), {
      params: [
        { name: 'sg_r', type: 'float' },
        { name: 'a', type: 'float' },
      ],
      shapes: ['a'],
    });
    expect(r.ok ? [] : r.errors.map((e) => e.message)).toEqual([
      'The param sg_r: Names starting with sg_ are reserved for sdfgraph: rename "sg_r"',
      'Two params or shape inputs are called a',
    ]);
  });
});
