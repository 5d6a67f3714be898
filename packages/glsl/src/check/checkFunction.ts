// The package has no main or exports field: naming the file keeps Node from warning (DEP0151) on every run.
import { parse } from '@shaderfrog/glsl-parser/index.js';
import type { AstNode, FunctionNode, Program } from '@shaderfrog/glsl-parser/ast/index.js';
import { nameProblem } from '../names.js';
import type { CheckResult, CustomError, CustomSignature, Stmt } from '../types.js';
import { countIterations } from './checkFor.js';
import { checkBlock, type StmtContext } from './checkStmt.js';
import { positionOf, Scope } from './scope.js';
import { syntaxErrors, withoutComments } from './syntax.js';

/**
 * The most statements one call of f may execute; the CPU interpreter stops there too. Enough for a 1000-step loop
 * of 9 statements; the GPU runs it for every pixel at every march step, so more would stall the view.
 */
export const MAX_STEPS = 10_000;

const WRITE_F = 'Write the function float f(vec3 p) { ... return distance; }';

/**
 * Checks a custom node's code: exactly one function `float f(vec3 p)` in the subset of GLSL ES 3.00 that is
 * safe to splice into the scene shader: locals of float, int, bool, vec2-4, mat2-3 (initialized), if/else,
 * for loops with literal bounds (at most MAX_ITERATIONS), return, break, continue, the built-ins of BUILTINS
 * and calls to the shape inputs. No preprocessor, while/do, globals, uniforms, other functions, textures or
 * names starting sg_. Problems come with 1-based lines and columns of the code as written.
 * @example
 * const r = checkCustomFunction('float f(vec3 p) { return length(p) - radius; }', { params: [{ name: 'radius', type: 'float' }], shapes: [] });
 * if (r.ok) printCustomFunction(r.fn, { name: 'sg_custom0', shapeNames: [] });
 */
export function checkCustomFunction(code: string, signature: CustomSignature): CheckResult {
  const key = JSON.stringify([code, signature.params, signature.shapes]);
  const known = RESULTS.get(key);
  if (known) return known;
  const result = checkGuarded(code, signature);
  // Every compile checks every definition again, and the parser is slow: keep the last few answers.
  if (RESULTS.size >= CACHE_SIZE) RESULTS.delete(RESULTS.keys().next().value!);
  RESULTS.set(key, result);
  return result;
}

const CACHE_SIZE = 64;
/** Results by code and signature; results are never changed after they are made, so sharing them is safe. */
const RESULTS = new Map<string, CheckResult>();

function checkGuarded(code: string, signature: CustomSignature): CheckResult {
  try {
    return checkUnguarded(code, signature);
  } catch (e) {
    // A checker bug must not take the editor down with it: the body is refused, the last good shader stays.
    return { ok: false, errors: [{ line: 1, column: 1, message: `This code could not be checked (${String(e)})` }] };
  }
}

function checkUnguarded(code: string, signature: CustomSignature): CheckResult {
  const early = [...signatureErrors(signature), ...syntaxErrors(code)];
  if (early.length) return { ok: false, errors: early };
  if (!withoutComments(code).trim()) return { ok: false, errors: [{ line: 1, column: 1, message: WRITE_F }] };
  let program: Program;
  try {
    program = parse(code, { includeLocation: true, quiet: true });
  } catch (e) {
    return { ok: false, errors: [parseError(e, code)] };
  }
  const errors: CustomError[] = [];
  const at = (node: AstNode | null, message: string) => errors.push({ ...positionOf(node), message });
  const functions: FunctionNode[] = [];
  for (const node of program.program) {
    if (node.type === 'function') {
      const name = node.prototype.header.name.identifier;
      if (name === 'f') functions.push(node);
      else
        at(
          node,
          name === 'main'
            ? 'main is not allowed: the node body is the one function f'
            : `Only one function, f, is allowed: move ${name}'s code into f`,
        );
    } else if (node.type === 'preprocessor')
      at(node, 'Preprocessor directives (#define, #if, ...) are not allowed in a node body');
    else at(node, topLevelMessage(node));
  }
  if (functions.length === 0 && errors.length === 0) at(null, WRITE_F);
  if (functions.length > 1) at(functions[1]!, 'f is defined twice');
  if (errors.length || functions.length !== 1) return { ok: false, errors: sorted(errors) };

  const fn = functions[0]!;
  const slots = { next: 0 };
  const scope = new Scope(null, slots);
  const ctx: StmtContext = { scope, shapes: signature.shapes, errors, loops: 0 };
  const pointName = checkPrototype(fn, at);
  if (pointName === null) return { ok: false, errors: sorted(errors) };
  const clash = [...signature.params.map((p) => p.name), ...signature.shapes].find((n) => n === pointName);
  if (clash) {
    at(fn, `The point is called ${clash}, as a param or shape input is: rename one of them`);
    return { ok: false, errors: sorted(errors) };
  }
  scope.declare(pointName, 'vec3', 'point', 0);
  for (const p of signature.params) scope.declare(p.name, p.type, 'param', 0);
  // A function's parameters and its body share one scope (GLSL ES 3.00 §6.1), so the body's locals live in it.
  const body = checkBlock(fn.body.statements, ctx, scope);
  if (!errors.length && !returns(body))
    at(fn.body.rb as AstNode, 'f must end by returning the distance: return <float>;');
  const maxSteps = stepsOf(body);
  if (!errors.length && maxSteps > MAX_STEPS) {
    const loop = costliestLoop(body);
    errors.push({
      ...(loop ? { line: loop.line, column: loop.column } : positionOf(fn)),
      message:
        `f can run ${maxSteps.toLocaleString('en')} statements per point (loops multiply); at most ` +
        `${MAX_STEPS.toLocaleString('en')} are allowed, since it runs for every pixel at every march step`,
    });
  }
  if (errors.length) return { ok: false, errors: sorted(errors) };
  return {
    ok: true,
    fn: { point: pointName, params: signature.params, shapes: signature.shapes, body, slots: slots.next, maxSteps },
  };
}

function signatureErrors(sig: CustomSignature): CustomError[] {
  const errors: CustomError[] = [];
  const seen = new Set<string>();
  for (const [what, name] of [
    ...sig.params.map((p) => ['param', p.name] as const),
    ...sig.shapes.map((s) => ['shape input', s] as const),
  ]) {
    const problem =
      nameProblem(name) ?? (name === 'f' || name === 'p' ? `"${name}" is taken by the function f(vec3 p)` : null);
    if (problem) errors.push({ line: 1, column: 1, message: `The ${what} ${name}: ${problem}` });
    else if (seen.has(name))
      errors.push({ line: 1, column: 1, message: `Two params or shape inputs are called ${name}` });
    seen.add(name);
  }
  return errors;
}

function topLevelMessage(node: AstNode): string {
  const decl = node.type === 'declaration_statement' ? (node.declaration as AstNode) : null;
  if (decl?.type === 'function_prototype')
    return 'Function declarations are not allowed: the node body is the one function f';
  if (decl?.type === 'precision') return 'Precision statements are not allowed: the scene shader sets precision';
  const qualifiers = decl?.type === 'declarator_list' ? (decl.specified_type.qualifiers ?? []) : [];
  if (qualifiers.some((q) => 'token' in q && q.token === 'uniform'))
    return 'uniform is not allowed: declare a param of the node instead';
  return 'Nothing may be declared outside f: move it inside the function (declare params of the node for inputs)';
}

/** Checks `float f(vec3 p)`; returns the point's name, or null after recording the problem. */
function checkPrototype(fn: FunctionNode, at: (n: AstNode | null, m: string) => void): string | null {
  const header = fn.prototype.header;
  const ret = header.returnType.specifier.specifier as AstNode;
  const params = fn.prototype.parameters;
  const p = params[0];
  const pType = p?.specifier.specifier as AstNode | undefined;
  const wellFormed =
    ret.type === 'keyword' &&
    ret.token === 'float' &&
    !header.returnType.qualifiers?.length &&
    params.length === 1 &&
    p!.qualifier.length === 0 &&
    !p!.quantifier &&
    pType?.type === 'keyword' &&
    pType.token === 'vec3' &&
    !!p!.identifier;
  if (!wellFormed) {
    at(
      fn,
      'The function must be float f(vec3 p): one vec3 point in, a float distance out (params are visible by their names)',
    );
    return null;
  }
  const name = p!.identifier.identifier;
  const problem = nameProblem(name);
  if (problem) {
    at(p!, problem);
    return null;
  }
  return name;
}

/** True when every path through the statements ends in a return (a loop's body may not run, so it never counts). */
function returns(body: readonly Stmt[]): boolean {
  return body.some((s) => {
    if (s.kind === 'return') return true;
    if (s.kind === 'block') return returns(s.body);
    return s.kind === 'if' && !!s.else && returns([s.then]) && returns([s.else]);
  });
}

/**
 * The most statements a call can execute, counted as the CPU interpreter counts them: one per statement,
 * plus one per loop iteration; an if costs its costlier branch.
 */
export function stepsOf(body: readonly Stmt[]): number {
  let n = 0;
  for (const s of body) {
    if (s.kind === 'block') n += stepsOf(s.body);
    else if (s.kind === 'if') n += 1 + Math.max(stepsOf([s.then]), s.else ? stepsOf([s.else]) : 0);
    else if (s.kind === 'for') n += 1 + countIterations(s.from, s.compare, s.to, s.step) * (1 + stepsOf([s.body]));
    else n += 1;
  }
  return n;
}

/** The outermost loop that costs the most, where a body over the step limit is best fixed. */
function costliestLoop(body: readonly Stmt[]): (Stmt & { kind: 'for' }) | null {
  let best: (Stmt & { kind: 'for' }) | null = null;
  const visit = (s: Stmt): void => {
    if (s.kind === 'for') {
      if (!best || stepsOf([s]) > stepsOf([best])) best = s;
    } else if (s.kind === 'block') s.body.forEach(visit);
    else if (s.kind === 'if') [s.then, s.else].forEach((b) => b && visit(b));
  };
  body.forEach(visit);
  return best;
}

const sorted = (errors: CustomError[]) => [...errors].sort((a, b) => a.line - b.line || a.column - b.column);

function parseError(e: unknown, code: string): CustomError {
  const loc = (e as { location?: { start?: { line: number; column: number; offset: number } } }).location?.start;
  if (!loc) return { line: 1, column: 1, message: 'Syntax error' };
  const rest = code.slice(loc.offset);
  const word = /^\s*$/.test(rest) ? null : (/^[A-Za-z_0-9.]+|^\S/.exec(rest)?.[0] ?? null);
  return {
    line: loc.line,
    column: loc.column,
    message: word ? `Syntax error near "${word}"` : 'Syntax error: the code ends too early (a missing } or ;?)',
  };
}
