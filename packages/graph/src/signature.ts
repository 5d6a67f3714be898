import type { ParamValue, PortType, Vec3 } from './types.js';

/**
 * What the graph layer needs to know about a node kind to validate and edit documents.
 * The compiler's catalog provides the full definitions; the graph package depends only on this shape.
 */
export type ParamSpec =
  | NumericParamSpec<'float'>
  | NumericParamSpec<'int'>
  | { name: string; type: 'bool'; default: boolean; doc?: string }
  | { name: string; type: 'enum'; options: readonly string[]; default: string; doc?: string }
  | { name: string; type: 'vec3'; default: Vec3; min?: number; max?: number; step?: number; doc?: string }
  | { name: string; type: 'color'; default: Vec3; doc?: string };

/** A number-valued param. `int` params are loop counts and always have a hard `max`. */
export interface NumericParamSpec<T extends 'float' | 'int'> {
  name: string;
  type: T;
  default: number;
  min: number;
  max: number;
  step?: number;
  /** Suggests a logarithmic (or, for ranges through 0, soft) slider; absent, the editor decides from the range. */
  log?: boolean;
  doc?: string;
}

/** An input port. `variadic` ports accept many edges (ordered as they appear in the document). */
export interface InputSpec {
  name: string;
  type: PortType;
  variadic?: boolean;
}

/** The signature of one node kind. */
export interface KindSignature {
  id: string;
  title: string;
  category: string;
  inputs: readonly InputSpec[];
  /** The single output port `out`; `null` for the scene output node. */
  output: PortType | null;
  params: readonly ParamSpec[];
  /**
   * For kinds whose output type depends on a node's enum param (a definition's `def.param` node outputs the
   * type of the param it names): the param, and the output type for each of its options. Read it through
   * `nodeOutputType`.
   */
  outputFrom?: { param: string; types: Readonly<Record<string, PortType>> };
}

/** Looks kinds up by id. */
export type Catalog = ReadonlyMap<string, KindSignature>;

/** The port type a param exposes when it can be driven through an edge, or null when it cannot. */
export function paramPortType(spec: ParamSpec): PortType | null {
  if (spec.type === 'float') return 'float';
  if (spec.type === 'vec3') return 'vec3';
  if (spec.type === 'color') return 'color';
  return null;
}

/** All input ports of a kind: its declared inputs, then one port per drivable param (same name). */
export function inputPorts(sig: KindSignature): InputSpec[] {
  const ports: InputSpec[] = [...sig.inputs];
  for (const p of sig.params) {
    const type = paramPortType(p);
    if (type) ports.push({ name: p.name, type });
  }
  return ports;
}

/** The default values of every param of a kind. */
export function defaultParams(sig: KindSignature): Record<string, ParamValue> {
  const params: Record<string, ParamValue> = {};
  for (const p of sig.params) params[p.name] = Array.isArray(p.default) ? ([...p.default] as Vec3) : p.default;
  return params;
}

/** The type of a node's `out` port: the kind's output, or for `outputFrom` kinds the type its param picks. */
export function nodeOutputType(sig: KindSignature, params: Readonly<Record<string, ParamValue>>): PortType | null {
  if (!sig.outputFrom) return sig.output;
  const choice = params[sig.outputFrom.param];
  return typeof choice === 'string' && Object.hasOwn(sig.outputFrom.types, choice)
    ? sig.outputFrom.types[choice]
    : sig.output;
}

/** The output port name every kind uses. */
export const OUTPUT_PORT = 'out';
/** The kind id of the node whose `shape` input is the scene. */
export const OUTPUT_KIND = 'scene.output';
