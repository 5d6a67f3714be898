/**
 * The checked form of a custom node's body: a typed tree of the GLSL ES 3.00 subset that `checkCustomFunction`
 * accepts. The printer (GLSL text) and the CPU interpreter both walk this one tree, so they cannot disagree on
 * what the body means.
 */

/** The value types a body may use (GLSL ES 3.00 §4.1): no unsigned, integer vectors, bool vectors, arrays or structs. */
export type GlslType = 'float' | 'int' | 'bool' | 'vec2' | 'vec3' | 'vec4' | 'mat2' | 'mat3';

/** A declared param of the custom node: visible in the body as a variable of its type. */
export interface CustomParam {
  name: string;
  type: 'float' | 'vec3';
}

/** What `checkCustomFunction` needs to know about the node besides its code. */
export interface CustomSignature {
  params: readonly CustomParam[];
  /** Shape input names; each is callable in the body as `float name(vec3 q)`. */
  shapes: readonly string[];
}

/** A problem in a body, at a 1-based line and column of the code as the user wrote it. */
export interface CustomError {
  line: number;
  column: number;
  message: string;
}

/** Binary operators of the subset (GLSL ES 3.00 §5.1), without bitwise and shift operators. */
export type BinaryOp = '+' | '-' | '*' | '/' | '%' | '<' | '>' | '<=' | '>=' | '==' | '!=' | '&&' | '||' | '^^';

/** Assignment operators (§5.8); `a op= b` means `a = a op b`. */
export type AssignOp = '=' | '+=' | '-=' | '*=' | '/=' | '%=';

/** A typed expression. `slot` numbers a variable in the function's frame: p is 0, params follow, then locals. */
export type Expr =
  | { kind: 'number'; type: 'float' | 'int'; value: number; text: string }
  | { kind: 'bool'; type: 'bool'; value: boolean }
  | { kind: 'variable'; type: GlslType; name: string; slot: number }
  | { kind: 'call'; type: GlslType; name: string; args: Expr[] }
  | { kind: 'construct'; type: GlslType; args: Expr[] }
  | { kind: 'shape'; type: 'float'; name: string; index: number; arg: Expr }
  | { kind: 'unary'; type: GlslType; op: '-' | '+' | '!'; operand: Expr }
  | { kind: 'binary'; type: GlslType; op: BinaryOp; left: Expr; right: Expr }
  | { kind: 'ternary'; type: GlslType; condition: Expr; then: Expr; else: Expr }
  | { kind: 'swizzle'; type: GlslType; base: Expr; components: number[]; text: string }
  | { kind: 'index'; type: GlslType; base: Expr; index: number };

/** A place an assignment may write: a variable, or a swizzle or constant index of a place. */
export type Place =
  | { kind: 'variable'; type: GlslType; name: string; slot: number }
  | { kind: 'swizzle'; type: GlslType; base: Place; components: number[]; text: string }
  | { kind: 'index'; type: GlslType; base: Place; index: number };

/** One declared local: `type name = init`. Locals must be initialized, so no value is ever undefined. */
export interface LocalDecl {
  name: string;
  slot: number;
  type: GlslType;
  init: Expr;
}

/** A typed statement. Assignments and increments are statements of their own, never parts of expressions. */
export type Stmt =
  | { kind: 'declare'; constant: boolean; locals: LocalDecl[] }
  | { kind: 'assign'; op: AssignOp; target: Place; value: Expr }
  | { kind: 'increment'; op: '++' | '--'; target: Place }
  | { kind: 'expression'; expr: Expr }
  | { kind: 'if'; condition: Expr; then: Stmt; else: Stmt | null }
  | {
      kind: 'for';
      counter: { name: string; slot: number };
      from: number;
      compare: '<' | '<=' | '>' | '>=';
      to: number;
      step: number;
      body: Stmt;
      /** Where the loop starts in the code, for the message when the body's loops multiply past the step limit. */
      line: number;
      column: number;
    }
  | { kind: 'block'; body: Stmt[] }
  | { kind: 'return'; value: Expr }
  | { kind: 'break' }
  | { kind: 'continue' };

/** A body that passed `checkCustomFunction`: safe to print into a shader and to interpret on the CPU. */
export interface CheckedFunction {
  /** The name the code gave f's vec3 parameter (usually p). */
  point: string;
  params: readonly CustomParam[];
  shapes: readonly string[];
  body: Stmt[];
  /** Frame size: p, the params, then every local and loop counter. */
  slots: number;
  /** The most statements one call can execute (loops have constant bounds, so this is exact as a worst case). */
  maxSteps: number;
}

/** The outcome of checking a body: the checked function, or every problem found. */
export type CheckResult = { ok: true; fn: CheckedFunction } | { ok: false; errors: CustomError[] };
