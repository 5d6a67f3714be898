import type { GraphEdge, GraphNode, Vec3 } from '../types.js';

/**
 * User definitions (format version 2, issue 16): named subgraphs and GLSL distance functions that live in
 * the scene file. A node whose kind is `def.<id>` is an instance of the definition with that id.
 */

/** An exposed param of a definition; only the drivable types, so every param is also an input port. */
export type DefinitionParam =
  | { name: string; type: 'float'; default: number; min?: number; max?: number; doc?: string }
  | { name: string; type: 'vec3'; default: Vec3; min?: number; max?: number; doc?: string }
  | { name: string; type: 'color'; default: Vec3; doc?: string };

/** The body of a subgraph definition: ordinary nodes and edges, plus the id of its one `def.output` node. */
export interface DefinitionGraph {
  nodes: GraphNode[];
  edges: GraphEdge[];
  /** Id of the `def.output` node whose `shape` input is the definition's result. */
  output: string;
}

/** A bounding sphere declared for GLSL code (the compiler cannot derive one from user code). */
export interface GlslBound {
  center: Vec3;
  radius: number;
}

/** The body of a GLSL definition: one function `float f(vec3 p) { ... }` (checked by the compiler). */
export interface GlslBody {
  code: string;
  /** Declared Lipschitz bound of the distance, > 0 and at most 1000; absent means 1. */
  lipschitz?: number;
  /** Absent means unbounded. */
  bound?: GlslBound;
}

/** What every definition has, whatever its body. */
interface DefinitionHead {
  /** Identifier; instances have kind `def.<id>`. */
  id: string;
  /** Title in the palette and on instance headers. */
  name: string;
  doc?: string;
  params: DefinitionParam[];
  /** Names of the sdf input ports (may be empty); params and shapes share one namespace. */
  shapes: string[];
}

/** A definition whose body is a subgraph. */
export interface GraphDefinition extends DefinitionHead {
  graph: DefinitionGraph;
  glsl?: never;
}

/** A definition whose body is user-written GLSL. */
export interface GlslDefinition extends DefinitionHead {
  glsl: GlslBody;
  graph?: never;
}

/** One user definition: exactly one of `graph` or `glsl`. */
export type Definition = GraphDefinition | GlslDefinition;

/** Whether a definition's body is a subgraph (the alternative is GLSL code). */
export function isGraphDefinition(def: Definition): def is GraphDefinition {
  return def.graph !== undefined;
}

/** Kind ids of instances start with this; the rest is the definition id. */
export const DEFINITION_KIND_PREFIX = 'def.';
/** Inside a definition graph: the value of one of the definition's params (`params.name` picks it). */
export const PARAM_KIND = 'def.param';
/** Inside a definition graph: one of the definition's shape inputs (`params.name` picks it). */
export const SHAPE_KIND = 'def.shape';
/** Inside a definition graph: the node whose `shape` input is the definition's result. */
export const DEFINITION_OUTPUT_KIND = 'def.output';
/** Definition ids that would clash with the three inner kinds above. */
export const RESERVED_DEFINITION_IDS: readonly string[] = ['param', 'shape', 'output'];

/** The kind id of instances of definition `id`. */
export function definitionKind(id: string): string {
  return DEFINITION_KIND_PREFIX + id;
}

/**
 * The definition id an instance kind names, or null when `kind` is no instance kind (a built-in, or one of
 * the inner kinds `def.param`, `def.shape`, `def.output`).
 */
export function definitionIdOf(kind: string): string | null {
  if (!kind.startsWith(DEFINITION_KIND_PREFIX)) return null;
  const id = kind.slice(DEFINITION_KIND_PREFIX.length);
  return RESERVED_DEFINITION_IDS.includes(id) ? null : id;
}
