import { isGenType, isMatrix, type Value } from './glslTypes.js';
import type { GlslType } from './types.js';

/**
 * The built-in functions a body may call: those that GLSL ES 1.00 §8 and ES 3.00 §8 both have (the scene
 * compiles for WebGL 1 and 2), from §8.1 (angle and trigonometry), §8.2 (exponential), §8.3 (common), §8.4
 * (geometric) and §8.5 (matrix), on float types. Each entry holds its overloads (for the checker and its
 * messages) and its CPU meaning, so the two cannot drift apart. Left out: texture lookups, derivatives,
 * functions with `out` params, and the ES 3.00-only ones (ES3_ONLY in names.ts).
 */
export interface Builtin {
  /** Overloads as GLSL spells them, e.g. `clamp(genType x, float lo, float hi)`, for the messages. */
  usage: string;
  /** The result type for these argument types, or undefined when no overload matches. */
  resolve(args: readonly GlslType[]): GlslType | undefined;
  cpu(args: Value[]): Value;
}

// An overload's argument and result patterns: G is one genType shared by every G of the overload, M one
// matrix type, F float, V vec3.
type Pattern = 'G' | 'M' | 'F' | 'V';

function matchOverload(params: readonly Pattern[], result: Pattern, args: readonly GlslType[]): GlslType | undefined {
  if (params.length !== args.length) return undefined;
  let bound: GlslType | undefined;
  for (let i = 0; i < params.length; i++) {
    const [want, got] = [params[i]!, args[i]!];
    if (want === 'F' || want === 'V') {
      if (got !== (want === 'F' ? 'float' : 'vec3')) return undefined;
      continue;
    }
    if (!(want === 'G' ? isGenType(got) : isMatrix(got)) || (bound && bound !== got)) return undefined;
    bound = got;
  }
  if (result === 'F') return 'float';
  if (result === 'V') return 'vec3';
  return bound;
}

/** A built-in from its usage line, its overloads (`'G F'` -> result pattern) and its CPU function. */
function builtin(usage: string, overloads: Record<string, Pattern>, cpu: (args: Value[]) => Value): Builtin {
  const parsed = Object.entries(overloads).map(([ps, r]) => [ps.split(' ') as Pattern[], r] as const);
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
const scale = (v: Value, k: number): Value =>
  like(
    v,
    asArray(v).map((c) => c * k),
  );
const minus = (a: Value, b: Value): Value =>
  like(
    a,
    asArray(a).map((c, i) => c - asArray(b)[i]!),
  );

// §8.3: min returns y if y < x, else x; max returns y if x < y, else x; clamp is min(max(x, lo), hi).
const glslMin = (x: number, y: number) => (y < x ? y : x);
const glslMax = (x: number, y: number) => (x < y ? y : x);

const unary = (name: string, f: (x: number) => number): Builtin =>
  builtin(`${name}(genType x)`, { G: 'G' }, componentwise(f));
const withScalar = (name: string, a: string, b: string, f: (x: number, y: number) => number): Builtin =>
  builtin(
    `${name}(genType ${a}, genType ${b}) or ${name}(genType ${a}, float ${b})`,
    { 'G G': 'G', 'G F': 'G' },
    componentwise(f),
  );

/** Every callable built-in by name. */
export const BUILTINS: Readonly<Record<string, Builtin>> = {
  radians: unary('radians', (x) => (x * Math.PI) / 180),
  degrees: unary('degrees', (x) => (x * 180) / Math.PI),
  sin: unary('sin', Math.sin),
  cos: unary('cos', Math.cos),
  tan: unary('tan', Math.tan),
  asin: unary('asin', Math.asin),
  acos: unary('acos', Math.acos),
  atan: builtin('atan(genType y_over_x) or atan(genType y, genType x)', { G: 'G', 'G G': 'G' }, (args) =>
    componentwise(args.length === 1 ? Math.atan : Math.atan2)(args),
  ),
  pow: builtin('pow(genType x, genType y)', { 'G G': 'G' }, componentwise(Math.pow)),
  exp: unary('exp', Math.exp),
  log: unary('log', Math.log),
  exp2: unary('exp2', (x) => 2 ** x),
  log2: unary('log2', Math.log2),
  sqrt: unary('sqrt', Math.sqrt),
  inversesqrt: unary('inversesqrt', (x) => 1 / Math.sqrt(x)),
  abs: unary('abs', Math.abs),
  sign: unary('sign', Math.sign),
  floor: unary('floor', Math.floor),
  ceil: unary('ceil', Math.ceil),
  fract: unary('fract', (x) => x - Math.floor(x)),
  mod: withScalar('mod', 'x', 'y', (x, y) => x - y * Math.floor(x / y)),
  min: withScalar('min', 'x', 'y', glslMin),
  max: withScalar('max', 'x', 'y', glslMax),
  clamp: builtin(
    'clamp(genType x, genType lo, genType hi) or clamp(genType x, float lo, float hi)',
    { 'G G G': 'G', 'G F F': 'G' },
    componentwise((x, lo, hi) => glslMin(glslMax(x, lo), hi)),
  ),
  mix: builtin(
    'mix(genType x, genType y, genType a) or mix(genType x, genType y, float a)',
    { 'G G G': 'G', 'G G F': 'G' },
    componentwise((x, y, a) => x * (1 - a) + y * a),
  ),
  step: builtin(
    'step(genType edge, genType x) or step(float edge, genType x)',
    { 'G G': 'G', 'F G': 'G' },
    componentwise((edge, x) => (x < edge ? 0 : 1)),
  ),
  smoothstep: builtin(
    'smoothstep(genType e0, genType e1, genType x) or smoothstep(float e0, float e1, genType x)',
    { 'G G G': 'G', 'F F G': 'G' },
    componentwise((e0, e1, x) => {
      const t = glslMin(glslMax((x - e0) / (e1 - e0), 0), 1);
      return t * t * (3 - 2 * t);
    }),
  ),
  length: builtin('length(genType x)', { G: 'F' }, ([x]) => Math.sqrt(dot(x!, x!))),
  distance: builtin('distance(genType a, genType b)', { 'G G': 'F' }, ([a, b]) => {
    const d = minus(a!, b!);
    return Math.sqrt(dot(d, d));
  }),
  dot: builtin('dot(genType a, genType b)', { 'G G': 'F' }, ([a, b]) => dot(a!, b!)),
  cross: builtin('cross(vec3 a, vec3 b)', { 'V V': 'V' }, ([a, b]) => {
    const [x, y] = [a as number[], b as number[]];
    return [x[1]! * y[2]! - x[2]! * y[1]!, x[2]! * y[0]! - x[0]! * y[2]!, x[0]! * y[1]! - x[1]! * y[0]!];
  }),
  normalize: builtin('normalize(genType x)', { G: 'G' }, ([x]) => scale(x!, 1 / Math.sqrt(dot(x!, x!)))),
  faceforward: builtin('faceforward(genType N, genType I, genType Nref)', { 'G G G': 'G' }, ([n, i, nref]) =>
    dot(nref!, i!) < 0 ? n! : scale(n!, -1),
  ),
  reflect: builtin('reflect(genType I, genType N)', { 'G G': 'G' }, ([i, n]) => minus(i!, scale(n!, 2 * dot(n!, i!)))),
  refract: builtin('refract(genType I, genType N, float eta)', { 'G G F': 'G' }, ([i, n, e]) => {
    const [d, eta] = [dot(n!, i!), e as number];
    const k = 1 - eta * eta * (1 - d * d);
    if (k < 0) return scale(i!, 0);
    return minus(scale(i!, eta), scale(n!, eta * d + Math.sqrt(k)));
  }),
  matrixCompMult: builtin('matrixCompMult(mat x, mat y)', { 'M M': 'M' }, ([x, y]) =>
    (x as number[]).map((c, i) => c * (y as number[])[i]!),
  ),
};

/** True when `name` is a built-in the subset allows (own property only, so `constructor` is no built-in). */
export function isBuiltin(name: string): boolean {
  return Object.prototype.hasOwnProperty.call(BUILTINS, name);
}
