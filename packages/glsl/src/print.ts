import type { CheckedFunction, Expr, Place, Stmt } from './types.js';

/** How the printed function is named and how it reaches its shape inputs. */
export interface PrintOptions {
  /** The GLSL name of the printed function (the compiler's, e.g. `sg_custom0`). */
  name: string;
  /** The GLSL function to call for each shape input, in the order of the signature's `shapes`. */
  shapeNames: readonly string[];
}

/**
 * Writes a checked body as a GLSL ES 3.00 function `float NAME(vec3 p, <params>)`, params as arguments in
 * declared order (`float radius, vec3 tint`) and shape calls renamed. The text comes from the checked tree,
 * not from the user's characters, so nothing the checker did not see (comments, spacing tricks) reaches the shader.
 * @example
 * printCustomFunction(fn, { name: 'sg_custom0', shapeNames: ['sg_shape3'] });
 * // float sg_custom0(vec3 p, float radius) {\n  return sg_shape3(p) - radius;\n}
 */
export function printCustomFunction(fn: CheckedFunction, options: PrintOptions): string {
  const args = [`vec3 ${fn.point}`, ...fn.params.map((p) => `${p.type} ${p.name}`)].join(', ');
  const lines = [`float ${options.name}(${args}) {`];
  const w = new Writer(lines, options.shapeNames);
  for (const s of fn.body) w.stmt(s, 1);
  lines.push('}');
  return lines.join('\n');
}

// Operator precedence, higher binds tighter (GLSL ES 3.00 §5.1).
const PRECEDENCE: Record<string, number> = {
  '*': 14,
  '/': 14,
  '%': 14,
  '+': 13,
  '-': 13,
  '<': 11,
  '>': 11,
  '<=': 11,
  '>=': 11,
  '==': 10,
  '!=': 10,
  '&&': 6,
  '^^': 5,
  '||': 4,
};
const UNARY = 15;
const POSTFIX = 16;

class Writer {
  constructor(
    private readonly lines: string[],
    private readonly shapeNames: readonly string[],
  ) {}

  stmt(s: Stmt, depth: number): void {
    const pad = '  '.repeat(depth);
    switch (s.kind) {
      case 'declare':
        this.lines.push(
          `${pad}${s.constant ? 'const ' : ''}${s.locals[0]!.type} ${s.locals.map((l) => `${l.name} = ${this.expr(l.init)}`).join(', ')};`,
        );
        return;
      case 'assign':
        this.lines.push(`${pad}${this.place(s.target)} ${s.op} ${this.expr(s.value)};`);
        return;
      case 'increment':
        this.lines.push(`${pad}${this.place(s.target)}${s.op};`);
        return;
      case 'expression':
        this.lines.push(`${pad}${this.expr(s.expr)};`);
        return;
      case 'return':
        this.lines.push(`${pad}return ${this.expr(s.value)};`);
        return;
      case 'break':
      case 'continue':
        this.lines.push(`${pad}${s.kind};`);
        return;
      case 'block':
        this.lines.push(`${pad}{`);
        for (const b of s.body) this.stmt(b, depth + 1);
        this.lines.push(`${pad}}`);
        return;
      case 'if':
        this.ifChain(s, depth, pad);
        return;
      case 'for': {
        const i = s.counter.name;
        const step =
          s.step === 1 ? `${i}++` : s.step === -1 ? `${i}--` : s.step > 0 ? `${i} += ${s.step}` : `${i} -= ${-s.step}`;
        this.lines.push(`${pad}for (int ${i} = ${s.from}; ${i} ${s.compare} ${s.to}; ${step}) {`);
        this.inner(s.body, depth + 1);
        this.lines.push(`${pad}}`);
        return;
      }
    }
  }

  /** `if (a) {...} else if (b) {...} else {...}`: an else holding only an if prints as else if. */
  private ifChain(s: Stmt & { kind: 'if' }, depth: number, pad: string): void {
    this.lines.push(`${pad}if (${this.expr(s.condition)}) {`);
    this.inner(s.then, depth + 1);
    let rest = s.else;
    while (rest) {
      const only = rest.kind === 'block' && rest.body.length === 1 ? rest.body[0]! : rest;
      if (only.kind === 'if') {
        this.lines.push(`${pad}} else if (${this.expr(only.condition)}) {`);
        this.inner(only.then, depth + 1);
        rest = only.else;
      } else {
        this.lines.push(`${pad}} else {`);
        this.inner(rest, depth + 1);
        rest = null;
      }
    }
    this.lines.push(`${pad}}`);
  }

  /** The statements of a branch or loop body, inside braces the caller writes. */
  private inner(s: Stmt, depth: number): void {
    if (s.kind === 'block') for (const b of s.body) this.stmt(b, depth);
    else this.stmt(s, depth);
  }

  private place(p: Place): string {
    return this.expr(p as Expr);
  }

  expr(e: Expr): string {
    return this.withPrecedence(e).text;
  }

  private withPrecedence(e: Expr): { text: string; precedence: number } {
    switch (e.kind) {
      case 'number':
        return { text: e.text, precedence: e.value < 0 || Object.is(e.value, -0) ? UNARY : POSTFIX };
      case 'bool':
        return { text: String(e.value), precedence: POSTFIX };
      case 'variable':
        return { text: e.name, precedence: POSTFIX };
      case 'call':
        return { text: `${e.name}(${e.args.map((a) => this.expr(a)).join(', ')})`, precedence: POSTFIX };
      case 'construct':
        return { text: `${e.type}(${e.args.map((a) => this.expr(a)).join(', ')})`, precedence: POSTFIX };
      case 'shape':
        return { text: `${this.shapeNames[e.index]}(${this.expr(e.arg)})`, precedence: POSTFIX };
      case 'swizzle':
        return { text: `${this.operand(e.base, POSTFIX)}.${e.text}`, precedence: POSTFIX };
      case 'index':
        return { text: `${this.operand(e.base, POSTFIX)}[${e.index}]`, precedence: POSTFIX };
      case 'unary': {
        const inner = this.operand(e.operand, UNARY);
        // A space keeps - -x from reading as the decrement --x.
        return { text: `${e.op}${inner.startsWith(e.op) ? ' ' : ''}${inner}`, precedence: UNARY };
      }
      case 'binary': {
        const p = PRECEDENCE[e.op]!;
        return { text: `${this.operand(e.left, p)} ${e.op} ${this.operand(e.right, p + 1)}`, precedence: p };
      }
      case 'ternary':
        return {
          text: `${this.operand(e.condition, 4)} ? ${this.operand(e.then, 3)} : ${this.operand(e.else, 3)}`,
          precedence: 3,
        };
    }
  }

  /** An operand, in parentheses when it binds looser than its place needs. */
  private operand(e: Expr, needs: number): string {
    const { text, precedence } = this.withPrecedence(e);
    return precedence < needs ? `(${text})` : text;
  }
}
