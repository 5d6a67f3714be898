/**
 * Resolves the preprocessor conditionals of template text for one shader variant, so that the
 * assembled shader holds only the code the variant uses (shaders/raymarch/README.md).
 */

/** Macro values of a variant: a number (defined, with that value), or null (known to be undefined). */
export type MacroValues = ReadonlyMap<string, number | null>;

/**
 * Drops the branches of `#if` / `#ifdef` / `#ifndef` / `#elif` / `#else` / `#endif` that `macros`
 * rules out, and the directives themselves. A conditional that names a macro outside `macros` (one
 * the scene defines, such as SG_COUNT_PRIMITIVES) is kept as it is, for the GLSL preprocessor.
 * Expressions are C's: `defined`, `! && || == != < > <= >= + -`, integers and parentheses.
 *
 * @example
 * resolveConditionals('#if SG_AO\nao();\n#endif\nlight();', new Map([['SG_AO', 0]])); // 'light();'
 */
export function resolveConditionals(text: string, macros: MacroValues): string {
  const out: string[] = [];
  // kept: left for the GLSL preprocessor; active: lines inside are output; taken: a branch was chosen.
  const stack: { kept: boolean; outer: boolean; active: boolean; taken: boolean }[] = [];
  const lines = text.split('\n');
  lines.forEach((line, index) => {
    const where = `line ${index + 1}`;
    const m = /^\s*#\s*(if|ifdef|ifndef|elif|else|endif)\b(.*)$/.exec(line);
    const active = stack.length === 0 || stack[stack.length - 1].active;
    if (!m) {
      if (active) out.push(line);
      return;
    }
    const [, directive, rest] = m as unknown as [string, string, string];
    const top = stack[stack.length - 1];
    if (directive === 'if' || directive === 'ifdef' || directive === 'ifndef') {
      const cond =
        directive === 'if' ? evaluate(rest, macros) : definedness(rest.trim(), macros, directive === 'ifndef');
      if (cond === undefined) {
        stack.push({ kept: true, outer: active, active, taken: false });
        if (active) out.push(line);
      } else {
        stack.push({ kept: false, outer: active, active: active && cond !== 0, taken: cond !== 0 });
      }
      return;
    }
    if (!top) throw new Error(`template conditionals: #${directive} without #if at ${where}`);
    if (top.kept) {
      if (directive === 'endif') stack.pop();
      if (top.outer) out.push(line);
      return;
    }
    if (directive === 'endif') {
      stack.pop();
    } else if (directive === 'else') {
      top.active = top.outer && !top.taken;
      top.taken = true;
    } else {
      const cond = top.taken ? 0 : evaluate(rest, macros);
      if (cond === undefined) throw new Error(`template conditionals: #elif on an unknown macro at ${where}`);
      top.active = top.outer && cond !== 0;
      top.taken = top.taken || cond !== 0;
    }
  });
  if (stack.length > 0) throw new Error('template conditionals: #if without #endif');
  return out.join('\n');
}

function definedness(name: string, macros: MacroValues, negate: boolean): number | undefined {
  if (!macros.has(name)) return undefined;
  const defined = macros.get(name) !== null;
  return defined !== negate ? 1 : 0;
}

class UnknownMacro extends Error {}

/** The value of a conditional's expression, or undefined when it names a macro outside `macros`. */
function evaluate(expression: string, macros: MacroValues): number | undefined {
  const tokens = expression.replace(/\/\/.*$/, '').match(/[A-Za-z_]\w*|\d+|&&|\|\||==|!=|<=|>=|[()!<>+-]/g) ?? [];
  let at = 0;
  const peek = () => tokens[at];
  const next = () => tokens[at++];
  const value = (name: string) => {
    if (!macros.has(name)) throw new UnknownMacro(name);
    return macros.get(name) ?? 0;
  };
  const binary = (operand: () => number, ops: Record<string, (a: number, b: number) => number>) => () => {
    let a = operand();
    while (peek() !== undefined && Object.prototype.hasOwnProperty.call(ops, peek()!)) {
      const op = ops[next()!];
      a = op(a, operand());
    }
    return a;
  };
  const primary = (): number => {
    const t = next();
    if (t === undefined) throw new Error(`template conditionals: incomplete expression "${expression}"`);
    if (t === '!') return primary() === 0 ? 1 : 0;
    if (t === '-') return -primary();
    if (t === '(') {
      const v = or();
      if (next() !== ')') throw new Error(`template conditionals: missing ) in "${expression}"`);
      return v;
    }
    if (t === 'defined') {
      const paren = peek() === '(';
      if (paren) next();
      const name = next() ?? '';
      if (paren && next() !== ')') throw new Error(`template conditionals: missing ) in "${expression}"`);
      if (!macros.has(name)) throw new UnknownMacro(name);
      return macros.get(name) !== null ? 1 : 0;
    }
    if (/^\d+$/.test(t)) return Number(t);
    return value(t);
  };
  const b = (x: boolean) => (x ? 1 : 0);
  const add = binary(primary, { '+': (x, y) => x + y, '-': (x, y) => x - y });
  const rel = binary(add, {
    '<': (x, y) => b(x < y),
    '>': (x, y) => b(x > y),
    '<=': (x, y) => b(x <= y),
    '>=': (x, y) => b(x >= y),
  });
  const eq = binary(rel, { '==': (x, y) => b(x === y), '!=': (x, y) => b(x !== y) });
  const and = binary(eq, { '&&': (x, y) => b(x !== 0 && y !== 0) });
  const or = binary(and, { '||': (x, y) => b(x !== 0 || y !== 0) });
  try {
    const v = or();
    if (at !== tokens.length) throw new Error(`template conditionals: cannot read "${expression}"`);
    return v;
  } catch (e) {
    if (e instanceof UnknownMacro) return undefined;
    throw e;
  }
}
