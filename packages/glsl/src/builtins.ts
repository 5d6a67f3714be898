import { isGenType, isMatrix, type Value } from './glslTypes.js';
import { matrixDeterminant, matrixInverse, transpose } from './matrices.js';
import type { GlslType } from './types.js';

/**
 * The built-in functions a body may call: GLSL ES 3.00 §8.1 (angle and trigonometry), §8.2 (exponential),
 * §8.3 (common), §8.4 (geometric) and §8.5 (matrix), for the subset's types. Each entry holds its overloads
 * (for the checker and its messages) and its CPU meaning, so the two cannot drift apart. Left out: texture
 * lookups, derivatives, noise, functions with `out` params (modf) and those on bool or integer vectors.
 */
export interface Builtin {
  /** Overloads as GLSL spells them, e.g. `clamp(genType x, float lo, float hi)`, for the messages. */
  usage: string;
  /** The result type for these argument types, or undefined when no overload matches. */
  resolve(args: readonly GlslType[]): GlslType | undefined;
  cpu(args: Value[]): Value;
}

// An overload: argument patterns and a result pattern. G is one genType shared by every G of the overload,
// M one matrix type, F float, I int, V vec3.
type Pattern = 'G' | 'M' | 'F' | 'I' | 'V';

function matchOverload(params: readonly Pattern[], result: Pattern, args: readonly GlslType[]): GlslType | undefined {
  if (params.length !== args.length) return undefined;
  let bound: GlslType | undefined;
  for (let i = 0; i < params.length; i++) {
    const [want, got] = [params[i]!, args[i]!];
    if (want === 'F' || want === 'I' || want === 'V') {
      if (got !== { F: 'float', I: 'int', V: 'vec3' }[want]) return undefined;
      continue;
    }
    if (!(want === 'G' ? isGenType(got) : isMatrix(got)) || (bound && bound !== got)) return undefined;
    bound = got;
  }
  if (result === 'F') return 'float';
  if (result === 'I') return 'int';
  if (result === 'V') return 'vec3';
  return bound;
}

function builtin(usage: string, overloads: [string, Pattern][], cpu: (args: Value[]) => Value): Builtin {
  const parsed = overloads.map(([ps, r]) => [ps ? (ps.split(' ') as Pattern[]) : [], r] as const);
  return {
    usage,
    cpu,
    resolve: (args) => {
      for (const [ps, r] of parsed) {
        const t = matchOverload(ps, r, args);
        if (t) return t;
      }
      return undefined;
    },
  };
}

/** Applies a scalar function per component (§8: "component-wise"), a scalar argument standing for every component. */
function componentwise(f: (...xs: number[]) => number): (args: Value[]) => Value {
  return (args) => {
    const vector = args.find((a) => typeof a !== 'number') as number[] | undefined;
    if (!vector) return f(...(args as number[]));
    return vector.map((_, i) => f(...args.map((a) => (typeof a === 'number' ? a : a[i]!))));
  };
}

const asArray = (v: Value): number[] => (typeof v === 'number' ? [v] : v);
const like = (model: Value, xs: number[]): Value => (typeof model === 'number' ? xs[0]! : xs);
const dot = (a: Value, b: Value): number => asArray(a).reduce((s, x, i) => s + x * asArray(b)[i]!, 0);

const unary = (name: string, f: (x: number) => number, ints = false): Builtin =>
  builtin(
    `${name}(genType x)`,
    ints
      ? [
          ['G', 'G'],
          ['I', 'I'],
        ]
      : [['G', 'G']],
    componentwise(f),
  );

// GLSL's round leaves halves to the implementation (§8.3); roundEven is the defined one.
function roundEven(x: number): number {
  const f = Math.floor(x);
  const d = x - f;
  if (d !== 0.5) return Math.round(x);
  return f % 2 === 0 ? f : f + 1;
}

const clampNumber = (x: number, lo: number, hi: number) => Math.min(Math.max(x, lo), hi);

/** Every callable built-in by name. */
export const BUILTINS: Readonly<Record<string, Builtin>> = {
  radians: unary('radians', (x) => (x * Math.PI) / 180),
  degrees: unary('degrees', (x) => (x * 180) / Math.PI),
  sin: unary('sin', Math.sin),
  cos: unary('cos', Math.cos),
  tan: unary('tan', Math.tan),
  asin: unary('asin', Math.asin),
  acos: unary('acos', Math.acos),
  atan: builtin(
    'atan(genType y_over_x) or atan(genType y, genType x)',
    [
      ['G', 'G'],
      ['G G', 'G'],
    ],
    (args) => (args.length === 1 ? componentwise(Math.atan)(args) : componentwise(Math.atan2)(args)),
  ),
  sinh: unary('sinh', Math.sinh),
  cosh: unary('cosh', Math.cosh),
  tanh: unary('tanh', Math.tanh),
  asinh: unary('asinh', Math.asinh),
  acosh: unary('acosh', Math.acosh),
  atanh: unary('atanh', Math.atanh),
  pow: builtin('pow(genType x, genType y)', [['G G', 'G']], componentwise(Math.pow)),
  exp: unary('exp', Math.exp),
  log: unary('log', Math.log),
  exp2: unary('exp2', (x) => 2 ** x),
  log2: unary('log2', Math.log2),
  sqrt: unary('sqrt', Math.sqrt),
  inversesqrt: unary('inversesqrt', (x) => 1 / Math.sqrt(x)),
  abs: unary('abs', Math.abs, true),
  sign: unary('sign', Math.sign, true),
  floor: unary('floor', Math.floor),
  trunc: unary('trunc', Math.trunc),
  round: unary('round', Math.round),
  roundEven: unary('roundEven', roundEven),
  ceil: unary('ceil', Math.ceil),
  fract: unary('fract', (x) => x - Math.floor(x)),
  mod: builtin(
    'mod(genType x, genType y) or mod(genType x, float y)',
    [
      ['G G', 'G'],
      ['G F', 'G'],
    ],
    componentwise((x, y) => x - y * Math.floor(x / y)),
  ),
  min: builtin(
    'min(genType x, genType y) or min(genType x, float y) or min(int x, int y)',
    [
      ['G G', 'G'],
      ['G F', 'G'],
      ['I I', 'I'],
    ],
    componentwise((x, y) => (y < x ? y : x)),
  ),
  max: builtin(
    'max(genType x, genType y) or max(genType x, float y) or max(int x, int y)',
    [
      ['G G', 'G'],
      ['G F', 'G'],
      ['I I', 'I'],
    ],
    componentwise((x, y) => (x < y ? y : x)),
  ),
  clamp: builtin(
    'clamp(genType x, genType lo, genType hi) or clamp(genType x, float lo, float hi) or clamp(int x, int lo, int hi)',
    [
      ['G G G', 'G'],
      ['G F F', 'G'],
      ['I I I', 'I'],
    ],
    componentwise(clampNumber),
  ),
  mix: builtin(
    'mix(genType x, genType y, genType a) or mix(genType x, genType y, float a)',
    [
      ['G G G', 'G'],
      ['G G F', 'G'],
    ],
    componentwise((x, y, a) => x * (1 - a) + y * a),
  ),
  step: builtin(
    'step(genType edge, genType x) or step(float edge, genType x)',
    [
      ['G G', 'G'],
      ['F G', 'G'],
    ],
    componentwise((edge, x) => (x < edge ? 0 : 1)),
  ),
  smoothstep: builtin(
    'smoothstep(genType e0, genType e1, genType x) or smoothstep(float e0, float e1, genType x)',
    [
      ['G G G', 'G'],
      ['F F G', 'G'],
    ],
    componentwise((e0, e1, x) => {
      const t = clampNumber((x - e0) / (e1 - e0), 0, 1);
      return t * t * (3 - 2 * t);
    }),
  ),
  length: builtin('length(genType x)', [['G', 'F']], ([x]) => Math.sqrt(dot(x!, x!))),
  distance: builtin('distance(genType a, genType b)', [['G G', 'F']], ([a, b]) => {
    const d = asArray(a!).map((x, i) => x - asArray(b!)[i]!);
    return Math.sqrt(dot(d, d));
  }),
  dot: builtin('dot(genType a, genType b)', [['G G', 'F']], ([a, b]) => dot(a!, b!)),
  cross: builtin('cross(vec3 a, vec3 b)', [['V V', 'V']], ([a, b]) => {
    const [x, y] = [a as number[], b as number[]];
    return [x[1]! * y[2]! - x[2]! * y[1]!, x[2]! * y[0]! - x[0]! * y[2]!, x[0]! * y[1]! - x[1]! * y[0]!];
  }),
  normalize: builtin('normalize(genType x)', [['G', 'G']], ([x]) => {
    const l = Math.sqrt(dot(x!, x!));
    return like(
      x!,
      asArray(x!).map((c) => c / l),
    );
  }),
  faceforward: builtin('faceforward(genType N, genType I, genType Nref)', [['G G G', 'G']], ([n, i, nref]) =>
    dot(nref!, i!) < 0
      ? n!
      : like(
          n!,
          asArray(n!).map((c) => -c),
        ),
  ),
  reflect: builtin('reflect(genType I, genType N)', [['G G', 'G']], ([i, n]) => {
    const k = 2 * dot(n!, i!);
    return like(
      i!,
      asArray(i!).map((c, j) => c - k * asArray(n!)[j]!),
    );
  }),
  refract: builtin('refract(genType I, genType N, float eta)', [['G G F', 'G']], ([i, n, e]) => {
    const [d, eta] = [dot(n!, i!), e as number];
    const k = 1 - eta * eta * (1 - d * d);
    if (k < 0)
      return like(
        i!,
        asArray(i!).map(() => 0),
      );
    return like(
      i!,
      asArray(i!).map((c, j) => eta * c - (eta * d + Math.sqrt(k)) * asArray(n!)[j]!),
    );
  }),
  matrixCompMult: builtin('matrixCompMult(mat x, mat y)', [['M M', 'M']], ([x, y]) =>
    (x as number[]).map((c, i) => c * (y as number[])[i]!),
  ),
  transpose: builtin('transpose(mat m)', [['M', 'M']], ([m]) => transpose(m as number[])),
  determinant: builtin('determinant(mat m)', [['M', 'F']], ([m]) => matrixDeterminant(m as number[])),
  inverse: builtin('inverse(mat m)', [['M', 'M']], ([m]) => matrixInverse(m as number[])),
};

/** True when `name` is a built-in the subset allows (own property only, so `constructor` is no built-in). */
export function isBuiltin(name: string): boolean {
  return Object.prototype.hasOwnProperty.call(BUILTINS, name);
}
