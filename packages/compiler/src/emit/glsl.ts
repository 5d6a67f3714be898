import type { IrMaterial, IrScene, IrShape, IrUnion, IrValue, IrValueNode } from '../ir/types.js';
import { openShapes } from '../ir/walk.js';
import { callDefinition, type DefinitionFunctions } from './definitionGlsl.js';
import { glslLiteral } from './format.js';
import type { CullingPlan, CullSlot } from '../plan/cullPlan.js';
import type { GroundSplit } from '../plan/ground.js';
import { writeUnion } from './unionGlsl.js';
import { SceneWriter, type FunctionWriter, type Line } from './writer.js';

export type { Line } from './writer.js';

export interface EmitOptions {
  bake: boolean;
  /** The culling plan of every union (see planCulling). */
  culling: CullingPlan;
  /** With bake, the culling spheres to inline (centre xyz, radius w per slot). */
  bakedBounds?: (slots: CullSlot[]) => Float32Array;
  /** The ground plane to split off (findGround): adds `sdObjects`, `sdGroundPlane` and `sceneGround`. */
  ground?: GroundSplit | null;
}

export interface EmittedScene {
  /** `sdScene` and `sceneMaterial`, as tagged lines. */
  lines: Line[];
  cullSlots: CullSlot[];
  /** Library functions referenced by the kinds used. */
  library: Set<string>;
  /** Whether a culling loop was written: the scene code then needs SG_ZERO (see compile.ts). */
  usesCullLoop: boolean;
}

/**
 * Most lines emitGlsl writes. A shared shape is emitted once per distinct point it is evaluated at, so
 * a shape reused through different transforms along many paths multiplies (doubling per level of a
 * diamond); past this budget the shader is far beyond what a GPU driver compiles anyway.
 */
export const MAX_SCENE_LINES = 50_000;

/** Thrown by emitGlsl past MAX_SCENE_LINES; `nodeId` is the node emitted most often (`copies` times). */
export class SceneTooLarge extends Error {
  constructor(
    readonly nodeId: string,
    readonly copies: number,
  ) {
    super(`scene exceeds ${MAX_SCENE_LINES} lines`);
  }
}

const SWIZZLE = ['x', 'y', 'z', 'w'];
/**
 * distance: sdScene; material: sceneMaterial; objects: sdObjects (sdScene without the ground);
 * plane: sdGroundPlane (the ground alone, the same expression as in sdScene); ground: sceneGround.
 */
export type Mode = 'distance' | 'material' | 'objects' | 'plane' | 'ground';
const HEADERS: Record<Exclude<Mode, 'ground'>, string> = {
  distance: 'float sdScene(vec3 p) {',
  material: 'SgMaterial sceneMaterial(vec3 p) {',
  objects: 'float sdObjects(vec3 p) {',
  plane: 'float sdGroundPlane(vec3 p) {',
};

/** A shape's code at one point: its distance and material as GLSL expressions (mostly variables). */
export interface Result {
  d: string;
  m: string;
}

/**
 * Where a definition's body is being written: the GLSL expression of each of its params (the function's
 * parameter names, or for a body written inline the caller's argument expressions), and the shapes that
 * feed its shape inputs, written at `parent` (null: the function's own level).
 */
export interface EmitFrame {
  /** A number per frame, for cache keys: the same body node is other code in another frame. */
  key: number;
  params: readonly string[];
  inputs: readonly IrShape[];
  parent: EmitFrame | null;
}

/** What the functions of one scene share. */
export interface SceneContext {
  ir: IrScene;
  options: EmitOptions;
  writer: SceneWriter;
  library: Set<string>;
  /** A number per IR shape, for cache keys. */
  ids: Map<IrShape, number>;
  /** How often each shape was written, to name the culprit when the scene is too large. */
  copies: Map<IrShape, number>;
  /** With bake, the bounds inlined in place of `sg_B`. */
  baked: Float32Array | null;
  usesCullLoop: boolean;
  /** The shapes whose value depends on the instance they are evaluated for (see openShapes). */
  open: ReadonlySet<IrShape>;
  /** The functions written for definitions, in the order they must appear (callees first). */
  definitions: DefinitionFunctions;
  /** Frames made so far (for EmitFrame.key) and numbers of value nodes (for cache keys). */
  frames: number;
  valueIds: Map<IrValueNode, number>;
}

/** One function being written: shapes at a point are remembered as Results, points as variable names. */
export interface FunctionContext {
  scene: SceneContext;
  mode: Mode;
  w: FunctionWriter<Result | string>;
  /** Value nodes and Material values declared at the function's top, by node and frame. */
  values: Map<string, string>;
  materials: Map<string, string>;
}

/**
 * Emits the scene's GLSL functions from IR. Identifiers come from the compile's writer (`sg_`
 * prefix), never from user text; repeated evaluations of one node at one point are shared through
 * the writer's scopes (the common-subexpression part of the pipeline).
 */
export function emitGlsl(ir: IrScene, options: EmitOptions): EmittedScene {
  const { slots } = options.culling;
  const ids = new Map<IrShape, number>();
  const copies = new Map<IrShape, number>();
  const overflow = (): never => {
    const [most, n] = [...copies].reduce((a, b) => (b[1] > a[1] ? b : a));
    throw new SceneTooLarge(most.id, n);
  };
  const baked = options.bake && options.bakedBounds ? options.bakedBounds(slots) : null;
  const scene: SceneContext = {
    ir,
    options,
    writer: new SceneWriter(MAX_SCENE_LINES, overflow),
    library: new Set(),
    ids,
    copies,
    baked,
    usesCullLoop: false,
    open: openShapes(ir.root),
    definitions: { byKey: new Map(), lines: [], names: new Set() },
    frames: 0,
    valueIds: new Map(),
  };
  const blank: Line = { text: '', node: null };
  const lines = [...writeFunction(scene, 'distance'), blank, ...writeFunction(scene, 'material')];
  if (options.ground) {
    lines.push(
      blank,
      ...writeFunction(scene, 'objects'),
      blank,
      ...writeFunction(scene, 'plane'),
      blank,
      ...writeGround(scene, options.ground),
    );
  }
  // Definitions' functions come first: GLSL needs a function declared before it is called.
  lines.unshift(...scene.definitions.lines);
  return { lines, cullSlots: slots, library: scene.library, usesCullLoop: scene.usesCullLoop };
}

/** Starts writing a function of the scene in `mode`. */
export function begin(scene: SceneContext, mode: Mode): FunctionContext {
  return { scene, mode, w: scene.writer.begin<Result | string>(), values: new Map(), materials: new Map() };
}

function writeFunction(scene: SceneContext, mode: Exclude<Mode, 'ground'>): Line[] {
  const f = begin(scene, mode);
  const root = mode === 'plane' ? scene.options.ground!.plane : scene.ir.root;
  const result = shape(f, root, 'p', null);
  return f.w.finish(HEADERS[mode], mode === 'material' ? result.m : result.d);
}

/** `sceneGround()`: the split-off plane as vec4(unit normal, offset), for the template's ray intersection. */
function writeGround(scene: SceneContext, ground: GroundSplit): Line[] {
  const f = begin(scene, 'ground');
  const a = argExprs(f, ground.plane.args, null);
  return f.w.finish('vec4 sceneGround() {', `vec4(normalize(${a.normal}), ${a.offset})`, ground.plane.id);
}

/** The cache key part of a frame: values and shapes inside a definition are other code in each frame. */
const frameKey = (fr: EmitFrame | null): number => (fr ? fr.key : -1);

/**
 * A value argument as a GLSL expression; a value node is declared once per function (and frame), at its
 * top. A definition's param is what the frame has for it.
 */
export function valueExpr(f: FunctionContext, v: IrValue, fr: EmitFrame | null): string {
  if (v.t === 'const') return glslLiteral(v.value);
  if (v.t === 'slot') return v.type === 'vec3' ? `sg_P[${v.index}].xyz` : `sg_P[${v.index}].${SWIZZLE[v.component]}`;
  if (v.t === 'param') return fr!.params[v.index];
  const { valueIds } = f.scene;
  if (!valueIds.has(v.node)) valueIds.set(v.node, valueIds.size);
  const key = `${valueIds.get(v.node)}#${frameKey(fr)}`;
  const known = f.values.get(key);
  if (known) return known;
  const args = argExprs(f, v.node.args, fr);
  for (const lib of v.node.def.lib) f.scene.library.add(lib);
  const name = f.w.fresh('v');
  f.w.declare(`${v.node.def.output === 'float' ? 'float' : 'vec3'} ${name} = ${v.node.def.glsl(args)};`, v.node.id);
  f.values.set(key, name);
  return name;
}

function argExprs(f: FunctionContext, args: Record<string, IrValue>, fr: EmitFrame | null): Record<string, string> {
  const out: Record<string, string> = {};
  for (const [k, v] of Object.entries(args)) out[k] = valueExpr(f, v, fr);
  return out;
}

/** A point expression in a variable, shared by everything in scope that evaluates at the same point. */
function point(f: FunctionContext, expr: string, node: string): string {
  const key = `p:${expr}`;
  const hit = f.w.recall(key);
  if (typeof hit === 'string') return hit;
  const name = f.w.fresh('p');
  f.w.line(`vec3 ${name} = ${expr};`, node);
  f.w.remember(key, name);
  return name;
}

/** A shape's code at point `p` in frame `fr`, written once per scope. */
export function shape(f: FunctionContext, s: IrShape, p: string, fr: EmitFrame | null): Result {
  const { ids } = f.scene;
  if (!ids.has(s)) ids.set(s, ids.size);
  const key = `s:${ids.get(s)}@${p}#${frameKey(fr)}`;
  const hit = f.w.recall(key);
  if (hit && typeof hit !== 'string') return hit;
  const r = shapeUncached(f, s, p, fr);
  f.w.remember(key, r);
  return r;
}

function shapeUncached(f: FunctionContext, s: IrShape, p: string, fr: EmitFrame | null): Result {
  const { copies, library } = f.scene;
  copies.set(s, (copies.get(s) ?? 0) + 1);
  switch (s.op) {
    case 'empty':
      return { d: '1e10', m: 'sg_defaultMaterial' };
    case 'primitive': {
      s.def.lib.forEach((l) => library.add(l));
      const d = f.w.fresh('d');
      f.w.line(`float ${d} = ${s.def.glsl(p, argExprs(f, s.args, fr))};`, s.id);
      return { d, m: 'sg_defaultMaterial' };
    }
    case 'domain': {
      s.def.lib.forEach((l) => library.add(l));
      const args = argExprs(f, s.args, fr);
      const q = s.def.point ? point(f, s.def.point.glsl(p, args), s.id) : p;
      const child = shape(f, s.child, q, fr);
      if (!s.def.distance) return child;
      const d = f.w.fresh('d');
      f.w.line(`float ${d} = ${s.def.distance.glsl(child.d, p, args)};`, s.id);
      return { d, m: child.m };
    }
    case 'material': {
      const child = shape(f, s.child, p, fr);
      if (f.mode !== 'material') return child;
      return { d: child.d, m: materialVar(f, s, fr) };
    }
    case 'combine': {
      s.def.lib.forEach((l) => library.add(l));
      const a = shape(f, s.a, p, fr);
      const b = shape(f, s.b, p, fr);
      const args = argExprs(f, s.args, fr);
      const d = f.w.fresh('d');
      f.w.line(`float ${d} = ${s.def.glsl(a.d, b.d, args)};`, s.id);
      if (f.mode !== 'material') return { d, m: 'sg_defaultMaterial' };
      if (a.m === b.m) return { d, m: a.m };
      const m = f.w.fresh('m');
      f.w.line(`SgMaterial ${m} = sg_mixMaterial(${a.m}, ${b.m}, ${s.def.blend.glsl(a.d, b.d, args)});`, s.id);
      return { d, m };
    }
    case 'union':
      return union(f, s, p, fr);
    case 'call':
      return callDefinition(f, s, p, fr);
    // A shape input is what feeds the instance, written where the instance sits.
    case 'input':
      return shape(f, fr!.inputs[s.index], p, fr!.parent);
  }
}

/** A Material node's SgMaterial, declared once per function at its top (it does not depend on the point). */
function materialVar(f: FunctionContext, s: IrMaterial, fr: EmitFrame | null): string {
  const { ids } = f.scene;
  const key = `${ids.get(s)}#${frameKey(fr)}`;
  const known = f.materials.get(key);
  if (known) return known;
  const name = f.w.fresh('m');
  f.w.declare(`SgMaterial ${name} = ${s.def.glsl(argExprs(f, s.args, fr))};`, s.id);
  f.materials.set(key, name);
  return name;
}

/** A union: its plan's steps (emit/unionGlsl.ts), each child written by `shape` at the union's point. */
function union(f: FunctionContext, u: IrUnion, p: string, fr: EmitFrame | null): Result {
  const { options } = f.scene;
  const ground = options.ground;
  return writeUnion(
    {
      w: f.w,
      scene: f.scene,
      plan: options.culling.plans.get(u)!,
      material: f.mode === 'material',
      // sdObjects is sdScene without the ground plane.
      leaveOut: f.mode === 'objects' && u === ground?.union ? ground.child : null,
      evaluate: (child) => shape(f, child, p, fr),
    },
    u,
    p,
  );
}
