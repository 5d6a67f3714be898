import type { AstNode } from '@shaderfrog/glsl-parser/ast/index.js';
import { BUILTINS, isBuiltin } from '../builtins.js';
import { isEs3Only, isOtherBuiltin, isTextureFunction } from '../names.js';
import type { BinaryOp, Expr, GlslType } from '../types.js';
import { binaryType } from '../typing.js';
import { checkConstruct } from './construct.js';
import { CheckError, type ExprContext } from './scope.js';
import { checkIndex, checkSwizzle } from './selection.js';

const BINARY_OPS = new Set<string>(['+', '-', '*', '/', '%', '<', '>', '<=', '>=', '==', '!=', '&&', '||', '^^']);
const INT_MAX = 2147483647;

/** Checks one expression of the body and gives its typed form; throws CheckError at the first problem. */
export function checkExpr(node: AstNode, ctx: ExprContext): Expr {
  switch (node.type) {
    case 'float_constant': {
      const value = Number(node.token.replace(/[fF]$/, ''));
      if (!Number.isFinite(value)) throw new CheckError(node, `${node.token} is too large for a float`);
      // ES 1.00 has no f suffix (§4.1.4 of ES 3.00 added it), so the printed text drops it.
      return { kind: 'number', type: 'float', value, text: node.token.replace(/[fF]$/, '') };
    }
    case 'int_constant':
      if (/[uU]$/.test(node.token))
        throw new CheckError(node, `Unsigned integers (${node.token}) are not supported: use int or float`);
      return intLiteral(node, node.token);
    case 'uint_constant':
      throw new CheckError(node, `Unsigned integers (${node.token}) are not supported: use int or float`);
    case 'bool_constant':
      return { kind: 'bool', type: 'bool', value: node.token === 'true' };
    case 'identifier':
      return variable(node, node.identifier, ctx);
    case 'group':
      return checkExpr(node.expression, ctx);
    case 'unary':
      return unary(node, ctx);
    case 'binary': {
      const op = node.operator.literal;
      if (!BINARY_OPS.has(op)) throw new CheckError(node, `The operator ${op} is not supported (no bitwise operators)`);
      const [left, right] = [checkExpr(node.left, ctx), checkExpr(node.right, ctx)];
      const type = binaryType(op as BinaryOp, left.type, right.type);
      if (!isType(type)) throw new CheckError(node, type);
      return { kind: 'binary', type, op: op as BinaryOp, left, right };
    }
    case 'ternary': {
      const condition = checkExpr(node.expression, ctx);
      if (condition.type !== 'bool')
        throw new CheckError(node, `The condition before ? must be a bool, not ${condition.type}`);
      const [a, b] = [checkExpr(node.left, ctx), checkExpr(node.right, ctx)];
      if (a.type !== b.type)
        throw new CheckError(node, `The two sides of ?: must have one type, not ${a.type} and ${b.type}`);
      return { kind: 'ternary', type: a.type, condition, then: a, else: b };
    }
    case 'postfix':
      return postfix(node, ctx);
    case 'function_call':
      return call(node, ctx);
    case 'assignment':
      throw new CheckError(node, 'An assignment must be a statement of its own (x = ...;), not part of an expression');
    default:
      throw new CheckError(node, `This kind of expression (${node.type}) is not supported in a node body`);
  }
}

const isType = (t: GlslType | string): t is GlslType => !t.includes(' ');

/** An int literal: decimal, octal (leading 0) or hexadecimal (0x) as GLSL ES 3.00 §4.1.3 writes them. */
function intLiteral(node: AstNode, token: string): Expr {
  const value = /^0[xX]/.test(token)
    ? parseInt(token.slice(2), 16)
    : /^0[0-7]+$/.test(token)
      ? parseInt(token, 8)
      : Number(token);
  if (!(value <= INT_MAX)) throw new CheckError(node, `${token} does not fit in an int (at most ${INT_MAX})`);
  return { kind: 'number', type: 'int', value, text: String(value) };
}

function variable(node: AstNode, name: string, ctx: ExprContext): Expr {
  const b = ctx.scope.lookup(name);
  if (b) return { kind: 'variable', type: b.type, name, slot: b.slot };
  if (ctx.shapes.includes(name) || isBuiltin(name))
    throw new CheckError(node, `${name} is a function: call it, as in ${name}(p)`);
  if (name.startsWith('gl_'))
    throw new CheckError(node, `Built-in variables such as ${name} are not available in a node body`);
  throw new CheckError(node, `Unknown name "${name}"`);
}

function unary(node: AstNode & { type: 'unary' }, ctx: ExprContext): Expr {
  const op = node.operator.literal;
  if (op === '++' || op === '--') throw new CheckError(node, `${op} must be a statement of its own (i${op};)`);
  if (op === '~') throw new CheckError(node, 'The operator ~ is not supported (no bitwise operators)');
  const operand = checkExpr(node.expression, ctx);
  if (op === '!') {
    if (operand.type !== 'bool') throw new CheckError(node, `! needs a bool, not ${operand.type}`);
  } else if (operand.type === 'bool') throw new CheckError(node, `${op} needs a number, vector or matrix, not bool`);
  // A negative literal stays a literal, so loop bounds like -5 read as constants.
  if (op === '-' && operand.kind === 'number')
    return {
      ...operand,
      value: -operand.value,
      text: operand.text.startsWith('-') ? operand.text.slice(1) : `-${operand.text}`,
    };
  return { kind: 'unary', type: operand.type, op, operand };
}

/** The parser nests suffixes (`a.xy[0]`) as postfix nodes; this lists the base and then each suffix in order. */
export function flattenPostfix(node: AstNode): AstNode[] {
  if (node.type !== 'postfix') return [node];
  return [...flattenPostfix(node.expression), ...flattenPostfix(node.postfix)];
}

function postfix(node: AstNode & { type: 'postfix' }, ctx: ExprContext): Expr {
  const [base, ...suffixes] = flattenPostfix(node);
  let e = checkExpr(base!, ctx);
  for (const s of suffixes) {
    if (s.type === 'field_selection') e = checkSwizzle(s, e);
    else if (s.type === 'quantifier') e = checkIndex(s, e);
    else if (s.type === 'literal' && (s.literal === '++' || s.literal === '--'))
      throw new CheckError(node, `${s.literal} must be a statement of its own (i${s.literal};)`);
    else throw new CheckError(s, 'This suffix is not supported');
  }
  return e;
}

/** The arguments of a call, without the comma literals the parser keeps among them. */
export const callArgs = (node: AstNode & { type: 'function_call' }): AstNode[] =>
  node.args.filter((a) => !(a.type === 'literal' && a.literal === ','));

function call(node: AstNode & { type: 'function_call' }, ctx: ExprContext): Expr {
  const callee = node.identifier;
  const checkArgs = () => callArgs(node).map((a) => checkExpr(a, ctx));
  // The parser reads some calls of unknown names as constructors of a user type; those are calls by name.
  const spec = callee.type === 'type_specifier' ? (callee.specifier as AstNode) : null;
  if (callee.type === 'type_specifier' && (spec!.type === 'keyword' || callee.quantifier))
    return checkConstruct(node, callee, checkArgs());
  const named = spec ?? callee;
  if (named.type !== 'identifier' && named.type !== 'type_name')
    throw new CheckError(node, 'Only named functions can be called');
  const name = named.identifier;
  const shape = ctx.shapes.indexOf(name);
  if (shape < 0 && !isBuiltin(name)) throw new CheckError(node, unknownFunction(name, ctx));
  const args = checkArgs();
  if (shape >= 0) {
    if (args.length !== 1 || args[0]!.type !== 'vec3')
      throw new CheckError(node, `The shape input ${name} takes one vec3 point: ${name}(p)`);
    return { kind: 'shape', type: 'float', name, index: shape, arg: args[0]! };
  }
  if (isBuiltin(name)) {
    const b = BUILTINS[name]!;
    const type = b.resolve(args.map((a) => a.type));
    if (!type)
      throw new CheckError(node, `${name}(${args.map((a) => a.type).join(', ')}) does not exist: use ${b.usage}`);
    return { kind: 'call', type, name, args };
  }
  throw new CheckError(node, unknownFunction(name, ctx));
}

function unknownFunction(name: string, ctx: ExprContext): string {
  if (name === 'f') return 'f cannot call itself: GLSL has no recursion';
  if (isTextureFunction(name)) return `Texture lookups (${name}) are not available in a node body`;
  if (isEs3Only(name))
    return `${name} is GLSL ES 3.00 only; scenes also compile for WebGL 1 (GLSL ES 1.00), which lacks it`;
  if (isOtherBuiltin(name)) return `The built-in ${name} is not supported in a node body`;
  if (ctx.scope.lookup(name)) return `${name} is a variable, not a function`;
  return `Unknown function "${name}"${ctx.shapes.length ? ` (shape inputs: ${ctx.shapes.join(', ')})` : ''}`;
}
