import type { IrCall, IrDefinition, IrShape } from '../ir/types.js';
import type { CustomShape } from '../kinds/custom/types.js';
import {
  begin,
  shape,
  valueExpr,
  type EmitFrame,
  type FunctionContext,
  type Result,
  type SceneContext,
} from './glsl.js';
import type { Line } from './writer.js';

/**
 * Instances of definitions, for emitGlsl. A graph definition is written once as a GLSL function of the
 * point and its params (`float sg_def_chainLink(vec3 p, float sg_a0, vec3 sg_a1)`), and each instance is
 * a call with its own argument expressions: uniform slots stay uniforms, so moving an instance's slider
 * changes only packUniforms' values, never the code.
 *
 * Shape inputs are monomorphized: one function per distinct binding (the same definition fed by other
 * shapes is another function, `sg_def_chainLink_2`), since GLSL has no function values to pass. That is
 * sound when the shapes feeding the inputs depend on nothing of an enclosing instance (they are then
 * plain scene code that any function may write: see openShapes). When they do (an input fed, inside
 * another definition, by that definition's params or shape inputs), the instance's body is written
 * inline in its caller instead, with the caller's expressions as its params: the same code the expanded
 * twin would have.
 */

/** The definition functions of one compile: their lines in dependency order and their names. */
export interface DefinitionFunctions {
  /** Function name by definition, binding and variant. */
  byKey: Map<string, string>;
  /** Every function written so far, callees before callers (each is finished before its caller). */
  lines: Line[];
  /** Names taken, so that two definitions never share one. */
  names: Set<string>;
}

/** Thrown by emitGlsl for an instance of a GLSL definition whose shape input depends on an enclosing instance. */
export class UnsupportedInstance extends Error {
  constructor(
    readonly nodeId: string,
    readonly definition: string,
  ) {
    super(`instance ${nodeId} of GLSL definition ${definition} has an input that depends on its enclosing definition`);
  }
}

const BLANK: Line = { text: '', node: null };

/** An instance's code at point `p`: a call of its definition's function, or for an open binding its body inline. */
export function callDefinition(f: FunctionContext, s: IrCall, p: string, fr: EmitFrame | null): Result {
  const { scene } = f;
  const args = s.def.params.map((param) => valueExpr(f, s.args[param.name], fr));
  const closed = s.inputs.every((input) => !scene.open.has(input));
  const body = s.def.body;
  const d = f.w.fresh('d');
  if (body.kind === 'custom') {
    if (!closed) throw new UnsupportedInstance(s.id, s.def.id);
    const name = customFunction(scene, s.def, body.shape, s.inputs);
    f.w.line(`float ${d} = ${name}(${[p, ...args].join(', ')});`, s.id);
    return { d, m: 'sg_defaultMaterial' };
  }
  if (!closed) return shape(f, body.root, p, { key: scene.frames++, params: args, inputs: s.inputs, parent: fr });
  // A body without Material nodes (or inputs that may carry one) has the default material: the distance
  // function serves sceneMaterial too.
  const material = f.mode === 'material' && carriesMaterial(s.def);
  const name = graphFunction(scene, s.def, s.inputs, material);
  if (!material) {
    f.w.line(`float ${d} = ${name}(${[p, ...args].join(', ')});`, s.id);
    return { d, m: 'sg_defaultMaterial' };
  }
  const m = f.w.fresh('m');
  f.w.line(`float ${d};`, s.id);
  f.w.line(`SgMaterial ${m} = ${name}(${[p, ...args, d].join(', ')});`, s.id);
  return { d, m };
}

/** The function of a graph definition for one binding of its shape inputs, written on first use. */
function graphFunction(scene: SceneContext, def: IrDefinition, inputs: readonly IrShape[], material: boolean): string {
  const binding = bindingKey(scene, def, inputs);
  const key = `${binding}|${material ? 'material' : 'distance'}`;
  const known = scene.definitions.byKey.get(key);
  if (known) return known;
  const base = baseName(scene, def, binding);
  const name = material ? uniqueName(scene, `${base}_m`) : base;
  const g = begin(scene, material ? 'material' : 'distance');
  const params = def.params.map(() => g.w.fresh('a'));
  const root = def.body.kind === 'graph' ? def.body.root : null;
  const r = shape(g, root!, 'p', { key: scene.frames++, params, inputs, parent: null });
  const signature = ['vec3 p', ...def.params.map((param, i) => `${param.type} ${params[i]}`)];
  let header = `float ${name}(${signature.join(', ')}) {`;
  if (material) {
    // sceneMaterial needs the distance too (unions keep the nearest child's material): an out parameter.
    const out = g.w.fresh('o');
    g.w.line(`${out} = ${r.d};`, null);
    header = `SgMaterial ${name}(${[...signature, `out float ${out}`].join(', ')}) {`;
  }
  scene.definitions.lines.push(...inDefinition(def, g.w.finish(header, material ? r.m : r.d)), BLANK);
  scene.definitions.byKey.set(key, name);
  return name;
}

/**
 * A GLSL definition's function for one binding of its shape inputs: a function per input (the shape
 * that feeds it, at the point it is called with), then the adapter's text calling them.
 */
function customFunction(
  scene: SceneContext,
  def: IrDefinition,
  custom: CustomShape,
  inputs: readonly IrShape[],
): string {
  const binding = bindingKey(scene, def, inputs);
  const known = scene.definitions.byKey.get(binding);
  if (known) return known;
  const name = baseName(scene, def, binding);
  const shapeFunctions = inputs.map((input, i) => {
    const inputName = uniqueName(scene, `${name}_in${i}`);
    const g = begin(scene, 'distance');
    const r = shape(g, input, 'p', null);
    scene.definitions.lines.push(...g.w.finish(`float ${inputName}(vec3 p) {`, r.d), BLANK);
    return inputName;
  });
  const text = custom.glsl(name, shapeFunctions);
  scene.definitions.lines.push(
    ...inDefinition(
      def,
      text.split('\n').map((line) => ({ text: line, node: null })),
    ),
    BLANK,
  );
  scene.definitions.byKey.set(binding, name);
  return name;
}

/** Lines tagged with the definition they were written for (CompileResult.lineDefinitions). */
function inDefinition(def: IrDefinition, lines: Line[]): Line[] {
  return lines.map((line) => ({ ...line, definition: def.id }));
}

/** A definition and the shapes bound to its inputs, as a key: one function per distinct key. */
function bindingKey(scene: SceneContext, def: IrDefinition, inputs: readonly IrShape[]): string {
  const { ids } = scene;
  const numbers = inputs.map((input) => {
    if (!ids.has(input)) ids.set(input, ids.size);
    return ids.get(input);
  });
  return `${JSON.stringify(def.id)}[${numbers.join(',')}]`;
}

/** The function name of a binding: `sg_def_<id>` for the first, then `_2`, `_3`, ... */
function baseName(scene: SceneContext, def: IrDefinition, binding: string): string {
  const key = `name:${binding}`;
  const known = scene.definitions.byKey.get(key);
  if (known) return known;
  // GLSL identifiers: letters, digits and single underscores (two in a row are reserved), at most 256 long in WebGL.
  const clean =
    def.id
      .replace(/[^A-Za-z0-9]+/g, '_')
      .replace(/^_+|_+$/g, '')
      .slice(0, 64) || 'x';
  const name = uniqueName(scene, `sg_def_${clean}`);
  scene.definitions.byKey.set(key, name);
  return name;
}

/** `wanted`, or with the first free suffix `_2`, `_3`, ... ; taken from then on. */
function uniqueName(scene: SceneContext, wanted: string): string {
  const { names } = scene.definitions;
  let name = wanted;
  for (let n = 2; names.has(name); n++) name = `${wanted}_${n}`;
  names.add(name);
  return name;
}

/** Whether a definition's body can have a material other than the default: a Material node, or a shape input. */
function carriesMaterial(def: IrDefinition): boolean {
  if (def.body.kind !== 'graph') return false;
  const seen = new Set<IrShape>();
  const stack: IrShape[] = [def.body.root];
  while (stack.length > 0) {
    const s = stack.pop()!;
    if (seen.has(s)) continue;
    seen.add(s);
    if (s.op === 'material' || s.op === 'input') return true;
    if (s.op === 'call') {
      if (carriesMaterial(s.def)) return true;
      stack.push(...s.inputs);
    } else if (s.op === 'domain') stack.push(s.child);
    else if (s.op === 'combine') stack.push(s.a, s.b);
    else if (s.op === 'union') stack.push(...s.children);
  }
  return false;
}
