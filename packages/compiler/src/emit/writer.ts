/**
 * The writer that GLSL emission goes through, after regl's `createEnvironment` (lib/util/codegen.js):
 * one object per compile hands out identifiers from a single counter and keeps the line budget, and
 * one object per generated function owns its lines, its indentation and its scopes of remembered
 * values. Emitters call these instead of closing over counters and indentation of their own.
 */

/** A line of generated code and the graph node it came from (for the line map). */
export interface Line {
  text: string;
  node: string | null;
  /** Set on the lines of a definition's function: the definition's id (`node` is then a node of its graph). */
  definition?: string;
}

/** Two spaces a level, the style of the template's GLSL. */
const INDENT = '  ';

/**
 * Names and line budget of one compile. Every identifier it makes starts with `sg_`, a prefix that
 * no library function or user text uses, and comes from one counter, so the same graph always
 * yields the same names (no module-level state).
 */
export class SceneWriter {
  private counter = 0;
  private lineCount = 0;

  /**
   * @param maxLines the most body lines all functions together may write
   * @param overflow called (and expected to throw) when a line would pass `maxLines`
   */
  constructor(
    private readonly maxLines: number,
    private readonly overflow: () => never,
  ) {}

  /** A new identifier: `sg_` + `prefix` + the next number of this compile. */
  fresh(prefix: string): string {
    return `sg_${prefix}${this.counter++}`;
  }

  /** Starts a function body; `T` is what its scopes remember under a key. */
  begin<T>(): FunctionWriter<T> {
    return new FunctionWriter<T>(this);
  }

  /** Counts one body line against the budget. */
  count(): void {
    if (++this.lineCount > this.maxLines) this.overflow();
  }
}

/**
 * One generated function: declarations hoisted to its top, body lines at the current indentation, and
 * a stack of scopes. A value remembered in a scope is visible in it and in the scopes it opens, and
 * forgotten when it closes, so code inside one branch never reuses a variable declared in another.
 */
export class FunctionWriter<T> {
  private readonly top: Line[] = [];
  private readonly body: Line[] = [];
  private readonly scopes: Map<string, T>[] = [new Map()];
  private depth = 1;

  constructor(private readonly scene: SceneWriter) {}

  /** A new identifier of this compile (see SceneWriter.fresh). */
  fresh(prefix: string): string {
    return this.scene.fresh(prefix);
  }

  /** A body line at the current indentation, from graph node `node`. */
  line(text: string, node: string | null): void {
    this.scene.count();
    this.body.push({ text: INDENT.repeat(this.depth) + text, node });
  }

  /**
   * A declaration at the top of the function, before every body line: values that do not depend on
   * the point (value nodes, materials), so that every branch below can read them.
   */
  declare(text: string, node: string | null): void {
    this.top.push({ text: INDENT + text, node });
  }

  /** Runs `inner` one level deeper. */
  indented(inner: () => void): void {
    this.depth++;
    inner();
    this.depth--;
  }

  /** `open` (a line ending in `{`), then `inner` one level deeper, then `}`; all lines from `node`. */
  block(open: string, node: string | null, inner: () => void): void {
    this.line(open, node);
    this.indented(inner);
    this.line('}', node);
  }

  /** Runs `inner` in a new scope: what it remembers is forgotten afterwards. */
  scope(inner: () => void): void {
    this.scopes.push(new Map());
    inner();
    this.scopes.pop();
  }

  /** What this scope or an enclosing one remembers under `key`. */
  recall(key: string): T | undefined {
    for (let i = this.scopes.length - 1; i >= 0; i--) {
      const hit = this.scopes[i].get(key);
      if (hit !== undefined) return hit;
    }
    return undefined;
  }

  /** Remembers `value` under `key` in the innermost scope. */
  remember(key: string, value: T): void {
    this.scopes[this.scopes.length - 1].set(key, value);
  }

  /** The whole function: `header`, the declarations, the body, the return line (from `returnNode`) and `}`. */
  finish(header: string, returned: string, returnNode: string | null = null): Line[] {
    const close: Line[] = [
      { text: `${INDENT}return ${returned};`, node: returnNode },
      { text: '}', node: null },
    ];
    return [{ text: header, node: null }, ...this.top, ...this.body, ...close];
  }
}
