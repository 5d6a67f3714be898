import type { IrScene, IrShape, IrUnion, IrValue, IrValueNode } from '../ir/types.js';
import { glslFloat, glslLiteral } from './format.js';
import type { CullItem, CullingPlan, CullSlot } from '../plan/cullPlan.js';
import type { GroundSplit } from '../plan/ground.js';

/** A line of generated code and the graph node it came from. */
export interface Line {
  text: string;
  node: string | null;
}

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
type Mode = 'distance' | 'material' | 'objects' | 'plane' | 'ground';
interface Result {
  d: string;
  m: string;
}

/**
 * Emits the scene's two GLSL functions from IR. Identifiers are generated here from one counter per
 * compile (`sg_` prefix), never from user text; repeated evaluations of one node at one point are
 * shared through a scope-aware cache (the common-subexpression part of the pipeline).
 */
export function emitGlsl(scene: IrScene, options: EmitOptions): EmittedScene {
  const library = new Set<string>();
  const { plans, slots: cullSlots, style } = options.culling;
  const irIds = new Map<IrShape, number>();
  const irId = (s: IrShape) => {
    if (!irIds.has(s)) irIds.set(s, irIds.size);
    return irIds.get(s)!;
  };
  const planOf = (u: IrUnion) => plans.get(u)!;
  // Unions whose value reaches the scene's distance unchanged (through unions and materials only):
  // where lazy culling may stand a group's bound distance for the group's (a lower bound stays one
  // through a minimum, not through a subtraction or a rounding).
  const direct = new Set<IrUnion>();
  const markDirect = (s: IrShape) => {
    if (s.op === 'material') markDirect(s.child);
    else if (s.op === 'union' && !direct.has(s)) {
      direct.add(s);
      s.children.forEach(markDirect);
    }
  };
  if (style.lazy) markDirect(scene.root);
  const baked = options.bake && options.bakedBounds ? options.bakedBounds(cullSlots) : null;

  let counter = 0;
  let usesCullLoop = false;
  const fresh = (prefix: string) => `sg_${prefix}${counter++}`;
  let lineCount = 0;
  const copies = new Map<IrShape, number>();
  const countLine = () => {
    if (++lineCount <= MAX_SCENE_LINES) return;
    const [most, n] = [...copies].reduce((a, b) => (b[1] > a[1] ? b : a));
    throw new SceneTooLarge(most.id, n);
  };

  const emitFunction = (mode: Mode): Line[] => {
    const prelude: Line[] = [];
    const body: Line[] = [];
    const scopes: Map<string, Result | string>[] = [new Map()];
    const valueVars = new Map<IrValueNode, string>();
    let indent = 1;
    const line = (text: string, node: string | null) => {
      countLine();
      body.push({ text: '  '.repeat(indent) + text, node });
    };
    const cached = (key: string) => {
      for (let i = scopes.length - 1; i >= 0; i--) {
        const hit = scopes[i].get(key);
        if (hit !== undefined) return hit;
      }
      return undefined;
    };

    const valueExpr = (v: IrValue): string => {
      if (v.t === 'const') return glslLiteral(v.value);
      if (v.t === 'slot') return v.type === 'vec3' ? `sg_P[${v.index}].xyz` : `sg_P[${v.index}].${SWIZZLE[v.component]}`;
      const known = valueVars.get(v.node);
      if (known) return known;
      const args = argExprs(v.node.args);
      for (const lib of v.node.def.lib) library.add(lib);
      const name = fresh('v');
      prelude.push({ text: `  ${v.node.def.output === 'float' ? 'float' : 'vec3'} ${name} = ${v.node.def.glsl(args as never)};`, node: v.node.id });
      valueVars.set(v.node, name);
      return name;
    };
    const argExprs = (args: Record<string, IrValue>) => {
      const out: Record<string, string> = {};
      for (const [k, v] of Object.entries(args)) out[k] = valueExpr(v);
      return out;
    };
    const point = (expr: string, node: string): string => {
      const key = `p:${expr}`;
      const hit = cached(key);
      if (typeof hit === 'string') return hit;
      const name = fresh('p');
      line(`vec3 ${name} = ${expr};`, node);
      scopes[scopes.length - 1].set(key, name);
      return name;
    };

    const emit = (s: IrShape, p: string): Result => {
      const key = `s:${irId(s)}@${p}`;
      const hit = cached(key);
      if (hit && typeof hit !== 'string') return hit;
      const r = emitUncached(s, p);
      scopes[scopes.length - 1].set(key, r);
      return r;
    };

    const emitUncached = (s: IrShape, p: string): Result => {
      copies.set(s, (copies.get(s) ?? 0) + 1);
      switch (s.op) {
        case 'empty':
          return { d: '1e10', m: 'sg_defaultMaterial' };
        case 'primitive': {
          s.def.lib.forEach((l) => library.add(l));
          const d = fresh('d');
          line(`float ${d} = ${s.def.glsl(p, argExprs(s.args) as never)};`, s.id);
          return { d, m: 'sg_defaultMaterial' };
        }
        case 'domain': {
          s.def.lib.forEach((l) => library.add(l));
          const args = argExprs(s.args);
          const q = s.def.point ? point(s.def.point.glsl(p, args as never), s.id) : p;
          const child = emit(s.child, q);
          if (!s.def.distance) return child;
          const d = fresh('d');
          line(`float ${d} = ${s.def.distance.glsl(child.d, p, args as never)};`, s.id);
          return { d, m: child.m };
        }
        case 'material': {
          const child = emit(s.child, p);
          if (mode !== 'material') return child;
          return { d: child.d, m: valueVarFor(s) };
        }
        case 'combine': {
          s.def.lib.forEach((l) => library.add(l));
          const a = emit(s.a, p);
          const b = emit(s.b, p);
          const args = argExprs(s.args);
          const d = fresh('d');
          line(`float ${d} = ${s.def.glsl(a.d, b.d, args as never)};`, s.id);
          if (mode !== 'material') return { d, m: 'sg_defaultMaterial' };
          if (a.m === b.m) return { d, m: a.m };
          const m = fresh('m');
          line(`vec4 ${m} = mix(${a.m}, ${b.m}, ${s.def.blend.glsl(a.d, b.d, args as never)});`, s.id);
          return { d, m };
        }
        case 'union':
          return emitUnion(s, p);
      }
    };

    const materialVars = new Map<IrShape, string>();
    const valueVarFor = (s: Extract<IrShape, { op: 'material' }>): string => {
      const known = materialVars.get(s);
      if (known) return known;
      const name = fresh('m');
      prelude.push({ text: `  vec4 ${name} = ${s.def.glsl(argExprs(s.args) as never)};`, node: s.id });
      materialVars.set(s, name);
      return name;
    };

    const emitUnion = (u: IrUnion, p: string): Result => {
      const plan = planOf(u);
      const d = fresh('d');
      const m = mode === 'material' ? fresh('m') : 'sg_defaultMaterial';
      line(`float ${d} = 1e10;`, u.id);
      if (mode === 'material') line(`vec4 ${m} = sg_defaultMaterial;`, u.id);
      const take = (child: IrShape) => {
        const r = emit(child, p);
        if (mode !== 'material') line(`${d} = min(${d}, ${r.d});`, u.id);
        else line(`if (${r.d} < ${d}) { ${d} = ${r.d}; ${m} = ${r.m}; }`, u.id);
      };
      /** `sg_B[index]` as GLSL, or its baked value: xyz or w. */
      const bound = (index: number, part: 'xyz' | 'w'): string => {
        if (!baked) return `sg_B[${index}].${part}`;
        const o = index * 4;
        return part === 'w' ? glslFloat(baked[o + 3]) : `vec3(${glslFloat(baked[o])}, ${glslFloat(baked[o + 1])}, ${glslFloat(baked[o + 2])})`;
      };
      /**
       * Distance from p to a slot's bound (a lower bound on the distance to what it encloses): to a
       * sphere, or to a rounded box, as sdBox less the rounding (Quilez, "Distance functions").
       */
      const boundDistance = ({ index: i, box }: CullSlot): string => {
        if (!box) return `length(${p} - ${bound(i, 'xyz')}) - ${bound(i, 'w')}`;
        library.add('sdBox');
        return `sdBox(${p} - ${bound(i, 'xyz')}, ${bound(i + 1, 'xyz')}) - ${bound(i, 'w')}`;
      };
      /** The size of a slot's bound: a sphere's radius, a rounded box's half diagonal plus rounding. */
      const boundSize = ({ index: i, box }: CullSlot): string => bound(box ? i + 1 : i, 'w');
      const emitBody = (item: CullItem) => {
        scopes.push(new Map());
        if (item.kind === 'leaf') take(item.shape);
        else emitItems(item.items);
        scopes.pop();
      };
      // Children without a bound first, in order; then those with one, nearest bound first, until the
      // nearest left is no closer than the best distance so far (evaluateIr in eval/cpu.ts is the same).
      // A lone bound is a plain test; two or more are visited by a loop that picks the nearest
      // unvisited one each time, so that every child's code is written once. The fixed order (a culling
      // style for comparison) tests each in turn.
      // Lazy (the outer unions' distance functions): a picked group farther than sg_lazyFloor and than
      // sg_lazy times its size is not entered; its bound distance stands for it, which is no more than
      // the distance to anything in it, and ends the loop (see common.glsl; off unless a template
      // sets sg_lazy, so the CPU evaluator and exported snippets are exact).
      const lazy = mode !== 'material' && direct.has(u);
      const emitItems = (items: CullItem[]) => {
        for (const item of items) if (item.slot === null && item.kind === 'leaf') take(item.shape);
        const tested = items.filter((item): item is CullItem & { slot: CullSlot } => item.slot !== null);
        if (style.order === 'fixed') {
          for (const item of tested) {
            line(`if (${boundDistance(item.slot)} < ${d}) {`, u.id);
            indent++;
            emitBody(item);
            indent--;
            line('}', u.id);
          }
          return;
        }
        if (tested.length === 1) {
          line(`if (${boundDistance(tested[0].slot)} < ${d}) {`, u.id);
          indent++;
          emitBody(tested[0]);
          indent--;
          line('}', u.id);
          return;
        }
        if (tested.length === 0) return;
        const near = tested.map((item) => {
          const c = fresh('c');
          line(`float ${c} = ${boundDistance(item.slot)};`, u.id);
          return c;
        });
        const k = fresh('k');
        const nearest = fresh('n');
        line(`for (int ${k} = SG_ZERO; ${k} < ${tested.length}; ${k}++) {`, u.id);
        indent++;
        line(`float ${nearest} = ${near.reduce((a, b) => `min(${a}, ${b})`)};`, u.id);
        line(`if (!(${nearest} < ${d})) break;`, u.id);
        tested.forEach((item, i) => {
          const last = i === tested.length - 1;
          line(`${i === 0 ? '' : '} else '}${last ? '{' : `if (${nearest} == ${near[i]}) {`}`, u.id);
          indent++;
          line(`${near[i]} = 1e20;`, u.id);
          if (lazy) {
            line(`if (${nearest} > sg_lazyFloor && ${nearest} > sg_lazy * ${boundSize(item.slot)}) ${d} = min(${d}, ${nearest}); else {`, u.id);
            indent++;
          }
          emitBody(item);
          if (lazy) {
            indent--;
            line('}', u.id);
          }
          indent--;
        });
        line('}', u.id);
        indent--;
        line('}', u.id);
        usesCullLoop = true;
      };
      for (const child of plan.always) if (!(mode === 'objects' && u === options.ground?.union && child === options.ground.child)) take(child);
      emitItems(plan.items);
      return { d, m };
    };

    if (mode === 'ground') {
      const a = argExprs(options.ground!.plane.args);
      const ret = `  return vec4(normalize(${a.normal}), ${a.offset});`;
      return [{ text: 'vec4 sceneGround() {', node: null }, ...prelude, { text: ret, node: options.ground!.plane.id }, { text: '}', node: null }];
    }
    const result = emit(mode === 'plane' ? options.ground!.plane : scene.root, 'p');
    const headers: Record<Exclude<Mode, 'ground'>, string> = {
      distance: 'float sdScene(vec3 p) {',
      material: 'vec4 sceneMaterial(vec3 p) {',
      objects: 'float sdObjects(vec3 p) {',
      plane: 'float sdGroundPlane(vec3 p) {',
    };
    const header: Line = { text: headers[mode], node: null };
    const ret: Line = { text: `  return ${mode === 'material' ? result.m : result.d};`, node: null };
    return [header, ...prelude, ...body, ret, { text: '}', node: null }];
  };

  const lines = [...emitFunction('distance'), { text: '', node: null }, ...emitFunction('material')];
  if (options.ground) {
    lines.push({ text: '', node: null }, ...emitFunction('objects'), { text: '', node: null }, ...emitFunction('plane'), { text: '', node: null }, ...emitFunction('ground'));
  }
  return { lines, cullSlots, library, usesCullLoop };
}
