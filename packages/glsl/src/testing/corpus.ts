import type { CustomSignature } from '../types.js';

/** Bodies the checker accepts, shared by the printer's glslang test and the CPU tests. */
export const SIGNATURE: CustomSignature = {
  params: [
    { name: 'radius', type: 'float' },
    { name: 'tint', type: 'vec3' },
  ],
  shapes: ['a', 'b'],
};

const body = (...lines: string[]) => ['float f(vec3 p) {', ...lines.map((l) => '  ' + l), '}'].join('\n');

export const CORPUS: Record<string, string> = {
  sphere: body('return length(p) - radius;'),
  // Quilez, "Distance functions" (iquilezles.org/articles/distfunctions): sdBox.
  box: body('vec3 d = abs(p) - tint;', 'return length(max(d, 0.0)) + min(max(d.x, max(d.y, d.z)), 0.0);'),
  gyroid: body('vec3 q = p * 4.0;', 'return abs(dot(sin(q), cos(q.yzx))) / 4.0 - 0.05;'),
  folds: body(
    'float s = 1.0;',
    'for (int i = 0; i < 8; i++) {',
    '  if (i == 6) break;',
    '  if (i == 1) continue;',
    '  p = abs(p) - 0.5;',
    '  s *= 0.5;',
    '}',
    'return (length(p) - 0.3) * s;',
  ),
  countDown: body(
    'float t = 0.0;',
    'for (int i = 10; i >= 0; i -= 2) { t += float(i); }',
    'for (int j = 0; j <= 9; j += 3) { t -= 1.0; }',
    'return t;',
  ),
  matrices: body(
    'mat2 r = mat2(cos(0.5), sin(0.5), -sin(0.5), cos(0.5));',
    'p.xz = r * p.xz;',
    'mat3 m = mat3(1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 10.0);',
    'vec3 u = m * p;',
    'vec3 v = p * m;',
    'm[1] = vec3(0.5);',
    'return u.x - v.y + m[1].z + matrixCompMult(m, m)[2][2];',
  ),
  logic: body(
    'const float k = 2.0 * 1.5;',
    'int n = 7 / 2 - -1;',
    'bool far = length(p) > k && !(n == 1) || false ^^ true;',
    'return far ? float(n) : -k;',
  ),
  shapes: body('return min(a(p - tint), b(p + vec3(radius))) - 0.25;'),
  chain: body(
    'if (p.x > 0.0) {',
    '  return 1.0;',
    '} else if (p.y > 0.0) {',
    '  return 2.0;',
    '} else',
    '  return 3.0;',
  ),
  swizzles: body(
    'vec4 c = vec4(p, 1.0).wzyx;',
    'c.xz = c.zx;',
    'vec2 s = c.rg + c.st;',
    'return s.y * 2.0 + c.w - c.b;',
  ),
  builtins: body(
    'vec3 n = normalize(cross(p, vec3(0.0, 1.0, 0.0)));',
    'float x = atan(p.y, p.x) + atan(0.5) + pow(2.0, 3.0) + exp2(1.5) + log2(8.0) + inversesqrt(4.0);',
    'x += mod(-5.5, 2.0) + fract(-0.25) + sign(-3.0) + step(0.5, 0.25) + smoothstep(0.0, 2.0, 0.5);',
    'x += clamp(3.0, 0.0, 1.0) + mix(2.0, 4.0, 0.25) + degrees(radians(30.0)) + distance(p, n);',
    'x += dot(reflect(p, n), refract(p, n, 0.5)) + faceforward(n, p, p + n).x;',
    'return x;',
  ),
  clampedLoop: body(
    'float d = 1e10;',
    'for (int i = 0; i < 5; i++) {',
    '  vec3 c = vec3(float(i) * 0.5, 0.0, 0.0);',
    '  d = min(d, length(p - c) - 0.2);',
    '}',
    'return d;',
  ),
};
