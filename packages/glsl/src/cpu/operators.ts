import { componentCount, isMatrix, isScalar, isVector, type Value } from '../glslTypes.js';
import { matTimesMat, matTimesVec, vecTimesMat } from '../matrices.js';
import type { BinaryOp, GlslType } from '../types.js';

/**
 * CPU meanings of the operators and constructors, picked once per node of the checked tree from its operand
 * types. Integers are 32-bit two's complement: +, - and * keep the low 32 bits (GLSL ES 3.00 §4.1.3); division
 * by zero gives an undefined value in GLSL (§5.9), 0 here. Bools are 0 and 1.
 */
export type BinaryFn = (a: Value, b: Value) => Value;

const zip =
  (f: (x: number, y: number) => number): BinaryFn =>
  (a, b) => {
    if (typeof a === 'number' && typeof b === 'number') return f(a, b);
    if (typeof a === 'number') return (b as number[]).map((y) => f(a, y));
    if (typeof b === 'number') return a.map((x) => f(x, b));
    return a.map((x, i) => f(x, b[i]!));
  };

const FLOAT_OPS: Record<'+' | '-' | '*' | '/', (x: number, y: number) => number> = {
  '+': (x, y) => x + y,
  '-': (x, y) => x - y,
  '*': (x, y) => x * y,
  '/': (x, y) => x / y,
};

const INT_OPS: Record<'+' | '-' | '*' | '/' | '%', (x: number, y: number) => number> = {
  '+': (x, y) => (x + y) | 0,
  '-': (x, y) => (x - y) | 0,
  '*': (x, y) => Math.imul(x, y),
  // Integer division truncates towards zero; % takes the sign of the dividend (GLSL leaves negatives undefined).
  '/': (x, y) => (y === 0 ? 0 : Math.trunc(x / y) | 0),
  '%': (x, y) => (y === 0 ? 0 : (x % y) | 0),
};

const sameValue = (a: Value, b: Value): boolean =>
  typeof a === 'number' ? a === b : (a as number[]).every((x, i) => x === (b as number[])[i]);

/** The CPU function of a binary operator for these operand types (&& and || short-circuit, so the interpreter does them). */
export function binaryFn(op: BinaryOp, l: GlslType, r: GlslType): BinaryFn {
  switch (op) {
    case '<':
      return (a, b) => (a < b ? 1 : 0);
    case '>':
      return (a, b) => (a > b ? 1 : 0);
    case '<=':
      return (a, b) => (a <= b ? 1 : 0);
    case '>=':
      return (a, b) => (a >= b ? 1 : 0);
    case '==':
      return (a, b) => (sameValue(a, b) ? 1 : 0);
    case '!=':
      return (a, b) => (sameValue(a, b) ? 0 : 1);
    case '^^':
      return (a, b) => (a !== b ? 1 : 0);
    case '&&':
    case '||':
      throw new Error(`${op} short-circuits; the interpreter evaluates it`);
    case '%':
      return INT_OPS['%'] as BinaryFn;
    default:
      if (l === 'int') return INT_OPS[op] as BinaryFn;
      // §5.10: matrix * vector, vector * matrix and matrix * matrix are linear-algebra products.
      if (op === '*' && isMatrix(l) && isVector(r)) return (a, b) => matTimesVec(a as number[], b as number[]);
      if (op === '*' && isVector(l) && isMatrix(r)) return (a, b) => vecTimesMat(a as number[], b as number[]);
      if (op === '*' && isMatrix(l) && isMatrix(r)) return (a, b) => matTimesMat(a as number[], b as number[]);
      return zip(FLOAT_OPS[op]);
  }
}

/** Converts a scalar to a scalar type (§5.4.1): float to int truncates; anything to bool is != 0. */
function convert(x: number, to: GlslType): number {
  if (to === 'int') return Math.trunc(x) | 0;
  if (to === 'bool') return x !== 0 ? 1 : 0;
  return x;
}

/** The CPU function of a constructor of `type` from arguments of `args` types (§5.4.2). */
export function constructFn(type: GlslType, args: readonly GlslType[]): (values: Value[]) => Value {
  const n = componentCount(type);
  if (isScalar(type)) return ([v]) => convert(typeof v === 'number' ? v : v![0]!, type);
  if (args.length === 1 && args[0] === type) return ([v]) => v!;
  if (args.length === 1 && isScalar(args[0]!)) {
    if (isVector(type)) return ([v]) => new Array<number>(n).fill(v as number);
    const size = type === 'mat2' ? 2 : 3;
    return ([v]) => Array.from({ length: n }, (_, i) => (i % (size + 1) === 0 ? (v as number) : 0));
  }
  return (values) => values.flatMap((v) => (typeof v === 'number' ? [v] : v)).slice(0, n);
}
