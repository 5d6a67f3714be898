import type { Vec3 } from '@sdfgraph/graph';
import type { CombineDef, DomainDef, MaterialDef, PrimitiveDef, ValueDef } from '../kinds/types.js';
import type { CustomShape } from '../kinds/custom/types.js';

/**
 * The compiler's intermediate representation: a DAG of shape nodes evaluated at a point, whose
 * numeric arguments are uniform slots, baked constants or value-node expressions.
 */

/** Where one argument's value comes from. */
export type IrValue =
  | {
      t: 'slot';
      type: 'float' | 'vec3';
      index: number;
      component: number;
      nodeId: string;
      param: string;
      /** Set for a node inside a definition's graph: the definition's id (`nodeId` is then its node's id there). */
      definition?: string;
    }
  | { t: 'const'; value: number | Vec3 }
  | { t: 'value'; node: IrValueNode }
  /** Inside a definition's body: the value of its param `index` that the instance being evaluated passes. */
  | { t: 'param'; type: 'float' | 'vec3'; def: string; index: number };

/** A value node (number, time, math) with its own arguments. */
export interface IrValueNode {
  id: string;
  def: ValueDef;
  args: Record<string, IrValue>;
}

interface IrShapeBase {
  /** The graph node this IR node came from (for the line map and picking). */
  id: string;
}

/** An input that has nothing connected: distance "far away", contributes nothing. */
export interface IrEmpty extends IrShapeBase {
  op: 'empty';
}
export interface IrPrimitive extends IrShapeBase {
  op: 'primitive';
  def: PrimitiveDef;
  args: Record<string, IrValue>;
}
export interface IrDomain extends IrShapeBase {
  op: 'domain';
  def: DomainDef;
  args: Record<string, IrValue>;
  child: IrShape;
}
export interface IrCombine extends IrShapeBase {
  op: 'combine';
  def: CombineDef;
  args: Record<string, IrValue>;
  a: IrShape;
  b: IrShape;
}
export interface IrMaterial extends IrShapeBase {
  op: 'material';
  def: MaterialDef;
  args: Record<string, IrValue>;
  child: IrShape;
}
/** A hard union of any number of children; emitted with bounding-volume culling. */
export interface IrUnion extends IrShapeBase {
  op: 'union';
  children: IrShape[];
}

/** An instance of a definition: its body evaluated with this node's params and shape inputs. */
export interface IrCall extends IrShapeBase {
  op: 'call';
  def: IrDefinition;
  /** One value per definition param (by the definition's param name). */
  args: Record<string, IrValue>;
  /** One shape per definition shape input, in declaration order. */
  inputs: IrShape[];
}
/** Inside a definition's body: shape input `index` of the instance being evaluated. */
export interface IrInput extends IrShapeBase {
  op: 'input';
  def: string;
  index: number;
}

export type IrShape = IrEmpty | IrPrimitive | IrDomain | IrCombine | IrMaterial | IrUnion | IrCall | IrInput;

/** One param of a definition: name (as instances store it) and how it is carried. */
export interface IrDefParam {
  name: string;
  type: 'float' | 'vec3';
}

/**
 * A definition, lowered once and shared by all its instances: a graph body (whose `param` values and
 * `input` shapes refer to the instance), or a custom GLSL shape.
 */
export interface IrDefinition {
  id: string;
  params: IrDefParam[];
  shapes: string[];
  body: { kind: 'graph'; root: IrShape } | { kind: 'custom'; shape: CustomShape };
}

/** The lowered scene. */
export interface IrScene {
  root: IrShape;
  /** Number of vec4 uniform slots used by params. */
  paramVec4Count: number;
  slots: Extract<IrValue, { t: 'slot' }>[];
  usesTime: boolean;
}
