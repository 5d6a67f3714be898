import type { AstNode } from '@shaderfrog/glsl-parser/ast/index.js';
import type { Stmt } from '../types.js';
import { checkExpr } from './checkExpr.js';
import { checkNewName, incrementOf, type StmtContext } from './checkStmt.js';
import { CheckError, positionOf } from './scope.js';

/** The most iterations one loop may run; with the step limit (checkFunction) this keeps every body's cost known. */
export const MAX_ITERATIONS = 1000;

const MAX_LITERAL = 10_000_000;
const SHAPE = 'Write loops as for (int i = 0; i < 10; i++) with int literals for the start and the limit';

type ForNode = AstNode & { type: 'for_statement' };
type Compare = '<' | '<=' | '>' | '>=';

/**
 * A for loop with constant bounds: `for (int i = A; i CMP B; STEP)` where A and B are int literals, CMP is
 * < <= > or >=, and STEP is ++, --, += k or -= k with a literal k. The counter is read-only in the body, so the
 * iteration count is known before it runs (the GLSL ES 1.00 Appendix A rule, which ES 3.00 dropped; we keep it
 * because it bounds the work per pixel).
 */
export function checkFor(node: ForNode, ctx: StmtContext, checkBody: (body: AstNode, ctx: StmtContext) => Stmt): Stmt {
  const init = node.init as AstNode | null;
  if (!init || init.type !== 'declarator_list' || init.declarations.length !== 1) throw new CheckError(node, SHAPE);
  const typeNode = init.specified_type.specifier.specifier as AstNode;
  if (typeNode.type !== 'keyword' || typeNode.token !== 'int')
    throw new CheckError(init, `The loop counter must be an int. ${SHAPE}`);
  const decl = init.declarations[0]!;
  const name = decl.identifier.identifier;
  checkNewName(decl, name, ctx);
  const from = intConstant(decl.initializer ?? null, ctx, 'start');

  const cond = node.condition as AstNode | null;
  if (!cond || cond.type !== 'binary' || cond.left.type !== 'identifier' || cond.left.identifier !== name)
    throw new CheckError(cond ?? node, `The loop condition must compare ${name} with a limit, as in ${name} < 10`);
  const compare = cond.operator.literal as Compare;
  if (!['<', '<=', '>', '>='].includes(compare))
    throw new CheckError(cond, `Compare the counter with <, <=, > or >=, not ${compare}`);
  const to = intConstant(cond.right, ctx, 'limit');

  const step = stepOf(node.operation as AstNode | null, name, ctx, node);
  const iterations = countIterations(from, compare, to, step);
  if (iterations > MAX_ITERATIONS)
    throw new CheckError(
      node,
      iterations === Infinity
        ? 'This loop never ends: its step moves the counter away from the limit'
        : `This loop runs ${count(iterations)} times; one loop may run at most ${count(MAX_ITERATIONS)} times`,
    );

  const scope = ctx.scope.child();
  const counter = scope.declare(name, 'int', 'counter', positionOf(decl).line);
  const body = checkBody(node.body, { ...ctx, scope, loops: ctx.loops + 1 });
  return { kind: 'for', counter: { name, slot: counter.slot }, from, compare, to, step, body, ...positionOf(node) };
}

const count = (n: number) => n.toLocaleString('en');

function intConstant(node: AstNode | null, ctx: StmtContext, what: string): number {
  if (!node) throw new CheckError(null, SHAPE);
  const e = checkExpr(node, ctx);
  if (e.kind !== 'number' || e.type !== 'int')
    throw new CheckError(node, `The loop ${what} must be an int literal such as 10. ${SHAPE}`);
  // Small literals keep the counter far from int overflow, where GLSL wraps (§4.1.3) and a loop might never end.
  if (Math.abs(e.value) > MAX_LITERAL)
    throw new CheckError(node, `The loop ${what} must be between -${MAX_LITERAL} and ${MAX_LITERAL}`);
  return e.value;
}

function stepOf(node: AstNode | null, name: string, ctx: StmtContext, loop: AstNode): number {
  if (!node) throw new CheckError(loop, `The loop needs a step: ${name}++`);
  const inc = incrementOf(node);
  if (inc && inc.target.type === 'identifier' && inc.target.identifier === name) return inc.op === '++' ? 1 : -1;
  if (node.type === 'assignment' && node.left.type === 'identifier' && node.left.identifier === name) {
    const op = node.operator.literal;
    if (op === '+=' || op === '-=') {
      const k = intConstant(node.right, ctx, 'step');
      if (k <= 0) throw new CheckError(node, `The loop step must be a positive int literal, as in ${name} += 2`);
      return op === '+=' ? k : -k;
    }
  }
  throw new CheckError(
    node,
    `The loop step must be ${name}++, ${name}--, ${name} += k or ${name} -= k with an int literal k`,
  );
}

/**
 * How many times the body runs (Infinity if the step moves the counter away from a limit it has not reached). A
 * closed form, so a loop of 10^6 steps is reported with its own count: the counter takes from, from + step, ...
 * while the comparison holds.
 */
export function countIterations(from: number, compare: Compare, to: number, step: number): number {
  const up = compare === '<' || compare === '<=';
  const gap = up ? to - from : from - to; // how far the counter may still move towards the limit
  const inclusive = compare === '<=' || compare === '>=';
  if (gap < 0 || (gap === 0 && !inclusive)) return 0;
  if (up ? step < 0 : step > 0) return Infinity;
  const stride = Math.abs(step);
  return inclusive ? Math.floor(gap / stride) + 1 : Math.ceil(gap / stride);
}
