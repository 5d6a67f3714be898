import type { Diagnostic, Vec3 } from '@sdfgraph/graph';
import type { Bound } from '../../math/bounds.js';

/**
 * How a definition whose body is GLSL (FORMAT-V2 section 1: `"glsl": { code, lipschitz, bound }`) becomes
 * callable by the compiler. The compiler owns this interface; the adapter that implements it (parse, check,
 * print and interpret the body) lives in ./adapter.ts.
 */

/** A GLSL definition as the compiler hands it to the adapter. */
export interface GlslDefinitionInput {
  /** The definition's id (instances have kind `def.<id>`). */
  id: string;
  /** Its title as the palette and the inspector show it, which messages name it by. */
  name: string;
  /** Its params in declaration order (colour is carried as vec3). */
  params: readonly { name: string; type: 'float' | 'vec3' | 'color' }[];
  /** Its shape input names in order; the body may call each as `float <name>(vec3 q)`. */
  shapes: readonly string[];
  /** The user's text: exactly one function `float f(vec3 p) { ... }`. */
  code: string;
  /** The declared Lipschitz bound (> 0; default 1). */
  lipschitz: number;
  /** The declared bounding sphere; absent = unbounded. */
  bound?: { center: Vec3; radius: number };
  /** JSON path of the definition in the document (`definitions[3]`), for the diagnostics' paths. */
  path: string;
}

/** CPU arguments of a custom shape, keyed by param name: float params as numbers, vec3/colour as triples. */
export type CustomArgs = Readonly<Record<string, number | Vec3>>;

/** A checked GLSL definition, ready to be emitted once and called by each instance. */
export interface CustomShape {
  /**
   * The GLSL text to place once in the scene code: any helpers, then the function
   * `float <name>(vec3 p, <one argument per param, in declaration order: float, or vec3 for vec3/colour>)`.
   * Each shape input `shapes[i]` of the definition must be called as the function named `shapeFunctions[i]`
   * (already declared above the text, `float (vec3)`). Every identifier the text declares besides the
   * params must start with `name` (e.g. `<name>_helper`) so that two definitions never clash.
   */
  glsl(name: string, shapeFunctions: readonly string[]): string;
  /** The same distance on the CPU; `shapes[i]` evaluates shape input i at a point. */
  cpu(p: Vec3, args: CustomArgs, shapes: readonly ((q: Vec3) => number)[]): number;
  /** Upper bound of |grad f| (the declared lipschitz): the march divides its step by it. */
  lipschitz(args: CustomArgs): number;
  /** Bounding sphere in the instance's frame, or null when unbounded (the declared `bound`). */
  bounds(args: CustomArgs): Bound;
}

/**
 * Turns a GLSL definition into a CustomShape, or explains (diagnostics with paths like
 * `definitions[3].glsl.code`, the line in the message) why its code cannot be used.
 */
export type CompileCustom = (
  def: GlslDefinitionInput,
) => { ok: true; shape: CustomShape } | { ok: false; diagnostics: Diagnostic[] };
