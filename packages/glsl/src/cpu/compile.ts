import { BUILTINS } from '../builtins.js';
import { MAX_STEPS } from '../check/checkFunction.js';
import { isMatrix, matrixSize, type Value } from '../glslTypes.js';
import type { CheckedFunction, Expr, Place, Stmt } from '../types.js';
import { binaryFn, constructFn } from './operators.js';

/** A point or a vec3 value on the CPU. */
export type Vec3 = [number, number, number];

/** A custom node's distance on the CPU: params by name (float or vec3), shape inputs in the signature's order. */
export type CustomCpuFunction = (
  p: Vec3,
  params: Readonly<Record<string, number | Vec3>>,
  shapes: readonly ((q: Vec3) => number)[],
) => number;

export interface CpuOptions {
  /** Statements one call may execute before it gives up and returns NaN (default MAX_STEPS). */
  budget?: number;
}

interface Frame {
  slots: Value[];
  steps: number;
  budget: number;
  shapes: ((q: Vec3) => number)[];
  result: number;
}

type Run = (f: Frame) => Value;
/** What a statement tells its enclosing loop or function. */
const Flow = { Next: 0, Break: 1, Continue: 2, Return: 3 } as const;
type Flow = (typeof Flow)[keyof typeof Flow];
type Exec = (f: Frame) => Flow;

/** Thrown when a call runs out of steps; caught at the top of the call, never seen by a caller. */
class OutOfSteps {}

/**
 * Compiles a checked body into a tree of closures (no eval, no `new Function`) that computes what the printed
 * GLSL computes, in double instead of single precision. Each call may execute at most `budget` statements; a
 * call that needs more returns NaN, for its caller to report (with the checker's step limit a body alone never
 * does, but shape inputs that are themselves custom nodes add their own work).
 * @example
 * const f = compileCustomCpu(fn);
 * f([1, 0, 0], { radius: 0.5 }, []); // 0.5 for length(p) - radius
 */
export function compileCustomCpu(fn: CheckedFunction, options: CpuOptions = {}): CustomCpuFunction {
  const budget = options.budget ?? MAX_STEPS;
  const body = block(fn.body);
  const { params, shapes } = fn;
  const missing = () => NaN;
  return (p, paramValues, shapeFns) => {
    const slots = new Array<Value>(fn.slots);
    slots[0] = [p[0], p[1], p[2]];
    params.forEach((param, i) => {
      const v = paramValues[param.name];
      slots[i + 1] = v === undefined ? NaN : typeof v === 'number' ? v : [v[0], v[1], v[2]];
    });
    const frame: Frame = {
      slots,
      steps: 0,
      budget,
      shapes: shapes.map((_, i) => shapeFns[i] ?? missing),
      result: NaN,
    };
    try {
      body(frame);
    } catch (e) {
      if (e instanceof OutOfSteps) return NaN;
      throw e;
    }
    return frame.result;
  };
}

function tick(f: Frame): void {
  if (++f.steps > f.budget) throw new OutOfSteps();
}

function block(stmts: readonly Stmt[]): Exec {
  const runs = stmts.map(stmt);
  return (f) => {
    for (const r of runs) {
      const flow = r(f);
      if (flow !== Flow.Next) return flow;
    }
    return Flow.Next;
  };
}

function stmt(s: Stmt): Exec {
  switch (s.kind) {
    case 'block':
      return block(s.body);
    case 'declare': {
      const inits = s.locals.map((l) => [l.slot, expr(l.init)] as const);
      return (f) => {
        tick(f);
        for (const [slot, init] of inits) f.slots[slot] = init(f);
        return Flow.Next;
      };
    }
    case 'assign': {
      const write = writer(s.target);
      const value = expr(s.value);
      if (s.op === '=')
        return (f) => {
          tick(f);
          write(f, value(f));
          return Flow.Next;
        };
      const read = expr(s.target as Expr);
      const op = binaryFn(s.op.slice(0, -1) as '+', s.target.type, s.value.type);
      return (f) => {
        tick(f);
        write(f, op(read(f), value(f)));
        return Flow.Next;
      };
    }
    case 'increment': {
      const [write, read] = [writer(s.target), expr(s.target as Expr)];
      const delta = s.op === '++' ? 1 : -1;
      const int = s.target.type === 'int';
      return (f) => {
        tick(f);
        const v = (read(f) as number) + delta;
        write(f, int ? v | 0 : v);
        return Flow.Next;
      };
    }
    case 'expression': {
      const e = expr(s.expr);
      return (f) => {
        tick(f);
        e(f);
        return Flow.Next;
      };
    }
    case 'if': {
      const [cond, then, otherwise] = [expr(s.condition), stmt(s.then), s.else ? stmt(s.else) : null];
      return (f) => {
        tick(f);
        if (cond(f)) return then(f);
        return otherwise ? otherwise(f) : Flow.Next;
      };
    }
    case 'for':
      return loop(s);
    case 'return': {
      const value = expr(s.value);
      return (f) => {
        tick(f);
        f.result = value(f) as number;
        return Flow.Return;
      };
    }
    case 'break':
      return (f) => (tick(f), Flow.Break);
    case 'continue':
      return (f) => (tick(f), Flow.Continue);
  }
}

function loop(s: Stmt & { kind: 'for' }): Exec {
  const body = stmt(s.body);
  const { from, to, step, compare } = s;
  const slot = s.counter.slot;
  const holds = (i: number) =>
    compare === '<' ? i < to : compare === '<=' ? i <= to : compare === '>' ? i > to : i >= to;
  return (f) => {
    tick(f);
    // The counter is read-only in the body (the checker refuses writes), so the JS variable is the GLSL one.
    for (let i = from; holds(i); i += step) {
      tick(f);
      f.slots[slot] = i;
      const flow = body(f);
      if (flow === Flow.Break) break;
      if (flow === Flow.Return) return flow;
    }
    return Flow.Next;
  };
}

/** Writes a value to a place; vectors are never changed in place (values are shared), only replaced. */
function writer(p: Place): (f: Frame, v: Value) => void {
  if (p.kind === 'variable') {
    const slot = p.slot;
    return (f, v) => {
      f.slots[slot] = v;
    };
  }
  const [read, write] = [expr(p.base as Expr), writer(p.base)];
  if (p.kind === 'swizzle') {
    const comps = p.components;
    return (f, v) => {
      const cur = (read(f) as number[]).slice();
      comps.forEach((c, k) => (cur[c] = typeof v === 'number' ? v : v[k]!));
      write(f, cur);
    };
  }
  const index = p.index;
  if (isMatrix(p.base.type)) {
    const n = matrixSize(p.base.type);
    return (f, v) => {
      const cur = (read(f) as number[]).slice();
      for (let r = 0; r < n; r++) cur[index * n + r] = (v as number[])[r]!;
      write(f, cur);
    };
  }
  return (f, v) => {
    const cur = (read(f) as number[]).slice();
    cur[index] = v as number;
    write(f, cur);
  };
}

function expr(e: Expr): Run {
  switch (e.kind) {
    case 'number':
    case 'bool': {
      const v = e.kind === 'bool' ? (e.value ? 1 : 0) : e.value;
      return () => v;
    }
    case 'variable': {
      const slot = e.slot;
      return (f) => f.slots[slot]!;
    }
    case 'call': {
      const [args, impl] = [e.args.map(expr), BUILTINS[e.name]!.cpu];
      return (f) => impl(args.map((a) => a(f)));
    }
    case 'construct': {
      const [args, impl] = [
        e.args.map(expr),
        constructFn(
          e.type,
          e.args.map((a) => a.type),
        ),
      ];
      return (f) => impl(args.map((a) => a(f)));
    }
    case 'shape': {
      const [arg, index] = [expr(e.arg), e.index];
      return (f) => f.shapes[index]!(arg(f) as unknown as Vec3);
    }
    case 'unary': {
      const operand = expr(e.operand);
      if (e.op === '!') return (f) => (operand(f) ? 0 : 1);
      if (e.op === '+') return operand;
      const int = e.type === 'int';
      return (f) => {
        const v = operand(f);
        return typeof v === 'number' ? (int ? -v | 0 : -v) : v.map((x) => -x);
      };
    }
    case 'binary': {
      const [l, r] = [expr(e.left), expr(e.right)];
      if (e.op === '&&') return (f) => (l(f) ? r(f) : 0);
      if (e.op === '||') return (f) => (l(f) ? 1 : r(f));
      const op = binaryFn(e.op, e.left.type, e.right.type);
      return (f) => op(l(f), r(f));
    }
    case 'ternary': {
      const [c, a, b] = [expr(e.condition), expr(e.then), expr(e.else)];
      return (f) => (c(f) ? a(f) : b(f));
    }
    case 'swizzle': {
      const [base, comps] = [expr(e.base), e.components];
      if (comps.length === 1) return (f) => (base(f) as number[])[comps[0]!]!;
      return (f) => {
        const v = base(f) as number[];
        return comps.map((c) => v[c]!);
      };
    }
    case 'index': {
      const [base, index] = [expr(e.base), e.index];
      if (isMatrix(e.base.type)) {
        const n = matrixSize(e.base.type);
        return (f) => (base(f) as number[]).slice(index * n, index * n + n);
      }
      return (f) => (base(f) as number[])[index]!;
    }
  }
}
