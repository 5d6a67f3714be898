import type { AstNode } from '@shaderfrog/glsl-parser/ast/index.js';
import { LOCAL_TYPES, isTypeName } from '../glslTypes.js';
import { nameProblem } from '../names.js';
import type { AssignOp, BinaryOp, CustomError, Expr, LocalDecl, Place, Stmt } from '../types.js';
import { binaryType } from '../typing.js';
import { checkExpr, flattenPostfix } from './checkExpr.js';
import { checkFor } from './checkFor.js';
import { CheckError, positionOf, type ExprContext, type Scope } from './scope.js';
import { checkIndex, checkSwizzle } from './selection.js';

const aType = (t: string) => (t === 'int' ? 'an int' : `a ${t}`);

/** State of checking one body: the shape inputs, the errors so far and how deep in loops we are. */
export interface StmtContext extends ExprContext {
  errors: CustomError[];
  loops: number;
}

/** Checks the statements of a block in a new scope, recording each statement's problem and carrying on. */
export function checkBlock(nodes: readonly AstNode[], ctx: StmtContext, scope: Scope = ctx.scope.child()): Stmt[] {
  const inner = { ...ctx, scope };
  const out: Stmt[] = [];
  for (const node of nodes) {
    try {
      const s = checkStmt(node, inner);
      if (s) out.push(s);
    } catch (e) {
      if (!(e instanceof CheckError)) throw e;
      ctx.errors.push({ ...positionOf(e.node ?? node), message: e.message });
    }
  }
  return out;
}

/** Checks one statement; null for an empty statement (`;`). */
export function checkStmt(node: AstNode, ctx: StmtContext): Stmt | null {
  switch (node.type) {
    case 'declaration_statement':
      return declaration(node.declaration as AstNode, ctx);
    case 'expression_statement':
      return node.expression ? expressionStatement(node.expression as AstNode, ctx) : null;
    case 'compound_statement':
      return { kind: 'block', body: checkBlock(node.statements, ctx) };
    case 'if_statement': {
      const condition = checkExpr(node.condition, ctx);
      if (condition.type !== 'bool')
        throw new CheckError(node.condition, `An if condition must be a bool, not ${condition.type}`);
      const then = branch(node.body, ctx);
      const elseNode = (node.else ?? []).find((n) => n.type !== 'keyword');
      return { kind: 'if', condition, then, else: elseNode ? branch(elseNode, ctx) : null };
    }
    case 'for_statement':
      return checkFor(node, ctx, (body, inner) => branch(body, inner));
    case 'return_statement': {
      if (!node.expression) throw new CheckError(node, 'return needs the distance: return <float>;');
      const value = checkExpr(node.expression, ctx);
      if (value.type !== 'float') throw new CheckError(node, `f returns a float distance, not ${value.type}`);
      return { kind: 'return', value };
    }
    case 'break_statement':
    case 'continue_statement': {
      const word = node.type === 'break_statement' ? 'break' : 'continue';
      if (!ctx.loops) throw new CheckError(node, `${word} is only allowed inside a for loop`);
      return { kind: word };
    }
    case 'while_statement':
    case 'do_statement':
      throw new CheckError(
        node,
        'while and do loops are not allowed: use a for loop with constant bounds, for (int i = 0; i < 10; i++)',
      );
    case 'switch_statement':
      throw new CheckError(node, 'switch is not supported: use if / else');
    case 'discard_statement':
      throw new CheckError(node, 'discard is not allowed in a distance function');
    case 'preprocessor':
      throw new CheckError(node, 'Preprocessor directives (#define, #if, ...) are not allowed in a node body');
    default:
      throw new CheckError(node, `This statement (${node.type}) is not supported in a node body`);
  }
}

/** The body of an if or a loop: a block, or a single statement in a scope of its own (§6.1). */
function branch(node: AstNode, ctx: StmtContext): Stmt {
  if (node.type === 'compound_statement') return { kind: 'block', body: checkBlock(node.statements, ctx) };
  const body = checkBlock([node], ctx);
  return { kind: 'block', body };
}

function declaration(node: AstNode, ctx: StmtContext): Stmt {
  if (node.type === 'function_prototype' || node.type === 'function_header')
    throw new CheckError(node, 'Functions cannot be declared inside f');
  if (node.type === 'precision') throw new CheckError(node, 'Precision statements are not allowed in a node body');
  if (node.type !== 'declarator_list') throw new CheckError(node, 'This declaration is not supported in a node body');
  const qualifiers = (node.specified_type.qualifiers ?? []).map((q) => ('token' in q ? q.token : q.type));
  if (qualifiers.some((q) => q !== 'const'))
    throw new CheckError(
      node,
      `Qualifiers (${qualifiers.filter((q) => q !== 'const').join(' ')}) are not allowed on locals`,
    );
  const spec = node.specified_type.specifier;
  const typeNode = spec.specifier as AstNode;
  const typeName: string =
    typeNode.type === 'keyword'
      ? typeNode.token
      : typeNode.type === 'identifier' || typeNode.type === 'type_name'
        ? typeNode.identifier
        : 'struct';
  if (typeNode.type === 'struct') throw new CheckError(node, 'Structs are not supported in a node body');
  if (node.declarations.length === 0) throw new CheckError(node, `"${typeName}" on its own is not a statement`);
  if (spec.quantifier) throw new CheckError(node, 'Arrays are not supported in a node body');
  if (!isTypeName(typeName)) throw new CheckError(node, `Locals can be ${LOCAL_TYPES.join(', ')}; not ${typeName}`);
  const constant = qualifiers.includes('const');
  const locals: LocalDecl[] = node.declarations.map((d) => {
    const name = d.identifier.identifier;
    if (d.quantifier) throw new CheckError(d, 'Arrays are not supported in a node body');
    const kind = constant ? 'const' : 'local';
    try {
      checkNewName(d, name, ctx);
      if (!d.initializer) throw new CheckError(d, `Give ${name} a starting value: ${typeName} ${name} = ...;`);
      const init = checkExpr(d.initializer, ctx);
      if (init.type !== typeName)
        throw new CheckError(d, `${name} is a ${typeName} but its value is ${aType(init.type)}`);
      if (constant && !isConstant(init, ctx.scope))
        throw new CheckError(
          d,
          `A const needs a constant value (literals, other consts and built-ins of them); drop const from ${name}`,
        );
      const b = ctx.scope.declare(name, typeName, kind, positionOf(d).line);
      return { name, slot: b.slot, type: typeName, init };
    } catch (e) {
      // Declared all the same, so the name's later uses do not each report "Unknown name".
      if (!ctx.scope.lookup(name)) ctx.scope.declare(name, typeName, kind, positionOf(d).line);
      throw e;
    }
  });
  return { kind: 'declare', constant, locals };
}

/** A constant expression (GLSL ES 1.00 §4.3.2, ES 3.00 §4.3.3): literals, consts, and operators, constructors and built-ins of them. */
function isConstant(e: Expr, scope: Scope): boolean {
  switch (e.kind) {
    case 'number':
    case 'bool':
      return true;
    case 'variable':
      return scope.lookup(e.name)?.kind === 'const';
    case 'shape':
      return false;
    case 'call':
    case 'construct':
      return e.args.every((a) => isConstant(a, scope));
    case 'unary':
      return isConstant(e.operand, scope);
    case 'binary':
      return isConstant(e.left, scope) && isConstant(e.right, scope);
    case 'ternary':
      return isConstant(e.condition, scope) && isConstant(e.then, scope) && isConstant(e.else, scope);
    case 'swizzle':
    case 'index':
      return isConstant(e.base, scope);
  }
}

/** Refuses reserved names and names already visible (GLSL allows shadowing; a body reads clearer without it). */
export function checkNewName(node: AstNode, name: string, ctx: StmtContext): void {
  const problem = nameProblem(name);
  if (problem) throw new CheckError(node, problem);
  if (name === 'f') throw new CheckError(node, 'f is the function itself: choose another name');
  if (ctx.shapes.includes(name)) throw new CheckError(node, `${name} is a shape input: choose another name`);
  const b = ctx.scope.lookup(name);
  if (b)
    throw new CheckError(
      node,
      b.line
        ? `${name} is already declared at line ${b.line}`
        : `${name} is already a ${b.kind === 'point' ? 'parameter of f' : 'param of the node'}`,
    );
}

function expressionStatement(node: AstNode, ctx: StmtContext): Stmt {
  if (node.type === 'assignment') {
    const op = node.operator.literal as string;
    if (!['=', '+=', '-=', '*=', '/=', '%='].includes(op))
      throw new CheckError(node, `The operator ${op} is not supported (no bitwise operators)`);
    const target = checkPlace(node.left, ctx);
    const value = checkExpr(node.right, ctx);
    const result = op === '=' ? value.type : binaryType(op.slice(0, -1) as BinaryOp, target.type, value.type);
    if (result.includes(' ')) throw new CheckError(node, result);
    if (result !== target.type)
      throw new CheckError(
        node,
        `Cannot ${op === '=' ? 'assign' : 'apply ' + op} ${aType(value.type)} to ${aType(target.type)}`,
      );
    return { kind: 'assign', op: op as AssignOp, target, value };
  }
  const step = incrementOf(node);
  if (step) {
    const target = checkPlace(step.target, ctx);
    if (target.type !== 'float' && target.type !== 'int')
      throw new CheckError(node, `${step.op} needs an int or float, not ${target.type}`);
    return { kind: 'increment', op: step.op, target };
  }
  return { kind: 'expression', expr: checkExpr(node, ctx) };
}

/** `i++`, `++i`, `i--`, `--i` as the parser writes them. */
export function incrementOf(node: AstNode): { op: '++' | '--'; target: AstNode } | null {
  if (node.type === 'unary' && (node.operator.literal === '++' || node.operator.literal === '--'))
    return { op: node.operator.literal, target: node.expression };
  if (
    node.type === 'postfix' &&
    node.postfix.type === 'literal' &&
    (node.postfix.literal === '++' || node.postfix.literal === '--')
  )
    return { op: node.postfix.literal, target: node.expression };
  return null;
}

/** What an assignment writes: a writable variable, or a swizzle without repeats (§5.8) or a constant index of one. */
export function checkPlace(node: AstNode, ctx: StmtContext): Place {
  const [base, ...suffixes] = flattenPostfix(node);
  if (base!.type !== 'identifier') throw new CheckError(node, 'Only variables and their components can be assigned');
  const name = base!.identifier;
  const b = ctx.scope.lookup(name);
  if (!b) throw new CheckError(base!, `Unknown name "${name}"`);
  if (b.kind === 'const') throw new CheckError(node, `${name} is const and cannot change`);
  if (b.kind === 'counter') throw new CheckError(node, `The loop counter ${name} cannot change inside its loop`);
  let place: Place = { kind: 'variable', type: b.type, name, slot: b.slot };
  for (const s of suffixes) {
    if (s.type === 'field_selection') {
      const e = checkSwizzle(s, place as Expr) as Place & { kind: 'swizzle' };
      if (new Set(e.components).size !== e.components.length)
        throw new CheckError(s, `.${e.text} repeats a component, so it cannot be assigned`);
      place = { ...e, base: place };
    } else if (s.type === 'quantifier')
      place = { ...(checkIndex(s, place as Expr) as Place & { kind: 'index' }), base: place };
    else throw new CheckError(node, 'Only variables and their components can be assigned');
  }
  return place;
}
