import type { AstNode } from '@shaderfrog/glsl-parser/ast';
import type { GlslType } from '../types.js';

/** How a name came to be: the point, a param, a local, a `const` local or a loop counter (the last two read-only). */
export type BindingKind = 'point' | 'param' | 'local' | 'const' | 'counter';

export interface Binding {
  type: GlslType;
  slot: number;
  kind: BindingKind;
  /** 1-based line of the declaration (0 for the point and the params, declared by the node). */
  line: number;
}

/** A problem found while checking, at the AST node it concerns; caught per statement so one error does not hide the next. */
export class CheckError extends Error {
  constructor(
    readonly node: AstNode | null,
    message: string,
  ) {
    super(message);
  }
}

/** Nested variable scopes (GLSL ES 3.00 §4.2.2), with the frame's slot counter shared by all of them. */
export class Scope {
  private readonly vars = new Map<string, Binding>();

  constructor(
    private readonly parent: Scope | null,
    private readonly slots: { next: number },
  ) {}

  child(): Scope {
    return new Scope(this, this.slots);
  }

  lookup(name: string): Binding | undefined {
    return this.vars.get(name) ?? this.parent?.lookup(name);
  }

  /** Binds a name to a fresh slot. The caller has refused names already visible, so nothing is ever shadowed. */
  declare(name: string, type: GlslType, kind: BindingKind, line: number): Binding {
    const b = { type, slot: this.slots.next++, kind, line };
    this.vars.set(name, b);
    return b;
  }
}

/** What checking an expression needs besides the scope: the shape inputs the body may call. */
export interface ExprContext {
  scope: Scope;
  shapes: readonly string[];
}

/** The 1-based line and column of an AST node (the parser gives locations when asked with includeLocation). */
export function positionOf(node: AstNode | null): { line: number; column: number } {
  const start = node && firstLocated(node)?.location?.start;
  return start ? { line: start.line, column: start.column } : { line: 1, column: 1 };
}

// Some nodes (binary expressions) carry no location of their own; their leftmost located part stands for them.
function firstLocated(node: object): AstNode | null {
  if ('location' in node && node.location) return node as AstNode;
  for (const v of Object.values(node)) {
    if (v && typeof v === 'object') {
      const found = firstLocated(v as object);
      if (found) return found;
    }
  }
  return null;
}
