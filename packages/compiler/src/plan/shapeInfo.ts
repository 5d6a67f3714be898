import { encloseAll } from '../math/bounds.js';
import type { IrShape } from '../ir/types.js';
import type { Bound } from '../kinds/types.js';
import { enterCall, namedArgs, resolveArgs, type Env } from './env.js';

/** An empty input's bound: encloses nothing (negative radius), so unions ignore it. */
export const EMPTY_BOUND: Bound = { center: [0, 0, 0], radius: -1 };

const isEmpty = (b: Bound): boolean => b !== null && b.radius < 0;

/** Bounding sphere of a shape in its own frame for the current values; null when unbounded. */
export function shapeBound(node: IrShape, env: Env, memo = new Map<IrShape, Bound>()): Bound {
  const hit = memo.get(node);
  if (hit !== undefined) return hit;
  let b: Bound;
  switch (node.op) {
    case 'empty':
      b = EMPTY_BOUND;
      break;
    case 'primitive':
      b = node.def.bounds(resolveArgs(node.args, env));
      break;
    case 'domain': {
      const child = shapeBound(node.child, env, memo);
      b = isEmpty(child) ? EMPTY_BOUND : node.def.bounds(child, resolveArgs(node.args, env));
      break;
    }
    case 'material':
      b = shapeBound(node.child, env, memo);
      break;
    case 'combine': {
      const ba = shapeBound(node.a, env, memo);
      const bb = shapeBound(node.b, env, memo);
      if (isEmpty(ba) && isEmpty(bb)) b = EMPTY_BOUND;
      // With one side empty the result is a subset of the other side (union: it; intersection and
      // subtraction: less), so the other side's bound stays conservative.
      else if (isEmpty(ba)) b = bb;
      else if (isEmpty(bb)) b = ba;
      else b = node.def.bounds(ba, bb, resolveArgs(node.args, env));
      break;
    }
    case 'union': {
      const children = node.children.map((c) => shapeBound(c, env, memo)).filter((c) => !isEmpty(c));
      b = children.length === 0 ? EMPTY_BOUND : encloseAll(children);
      break;
    }
    // An instance is bounded as its definition's body with its own params (a memo of its own: the same
    // body node has another bound in another instance); a shape input as what feeds it, where it sits.
    case 'call': {
      const inner = enterCall(node, env);
      const body = node.def.body;
      b = body.kind === 'graph' ? shapeBound(body.root, inner, new Map()) : body.shape.bounds(namedArgs(inner));
      break;
    }
    case 'input': {
      const frame = env.frame!;
      b = shapeBound(frame.call.inputs[node.index], frame.parent);
      break;
    }
  }
  if (b && !(Number.isFinite(b.radius) && b.center.every(Number.isFinite))) b = null;
  memo.set(node, b);
  return b;
}

/** Upper bound of |grad f| for a shape (1 for exact distances), for the safe step factor. */
export function shapeLipschitz(node: IrShape, env: Env, memo = new Map<IrShape, number>()): number {
  const hit = memo.get(node);
  if (hit !== undefined) return hit;
  let l: number;
  switch (node.op) {
    case 'empty':
      l = 1;
      break;
    case 'primitive':
      l = node.def.lipschitz(resolveArgs(node.args, env));
      break;
    case 'domain':
      l = node.def.lipschitz(resolveArgs(node.args, env)) * shapeLipschitz(node.child, env, memo);
      break;
    case 'material':
      l = shapeLipschitz(node.child, env, memo);
      break;
    case 'combine':
      l =
        node.def.lipschitz(resolveArgs(node.args, env)) *
        Math.max(shapeLipschitz(node.a, env, memo), shapeLipschitz(node.b, env, memo));
      break;
    case 'union':
      l = Math.max(1, ...node.children.map((c) => shapeLipschitz(c, env, memo)));
      break;
    case 'call': {
      const inner = enterCall(node, env);
      const body = node.def.body;
      l = body.kind === 'graph' ? shapeLipschitz(body.root, inner) : body.shape.lipschitz(namedArgs(inner));
      break;
    }
    case 'input': {
      const frame = env.frame!;
      l = shapeLipschitz(frame.call.inputs[node.index], frame.parent);
      break;
    }
  }
  if (!Number.isFinite(l) || l < 1) l = Math.max(1, Number.isFinite(l) ? l : 20);
  memo.set(node, l);
  return l;
}

/** Whether the shape is bounded by structure (planes and infinite repetition are not). */
export function isBounded(node: IrShape, env: Env): boolean {
  return shapeBound(node, env) !== null;
}
