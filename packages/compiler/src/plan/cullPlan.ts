import type { IrShape, IrUnion } from '../ir/types.js';
import { childrenOf, openShapes } from '../ir/walk.js';
import { DEFAULT_CULL_STYLE, type CullStyle } from '../types.js';

/*
 * A static plan for culling a union's children by bounds. It depends only on structure (child order
 * and kinds), never on param values, so a value change never changes the shader. A costly child
 * alone is bounded by a sphere (one `sg_B` vec4: centre, radius); a group of children by a rounded
 * box (two: centre and rounding radius, then half extents), which hugs flat or long layouts that a
 * sphere would enclose with mostly empty space. Bound values live in `sg_B`, recomputed on the CPU
 * by `packUniforms`.
 *
 * The plan is the order of evaluation itself, as data: the GLSL emitter writes its steps and the CPU
 * evaluator runs them, so the two cannot drift apart.
 */

/** One step of a union's evaluation, in the order both the GLSL and the CPU evaluator take it. */
export type CullStep =
  /** Evaluate `shape` and keep it where it is nearer than the best so far. */
  | { kind: 'take'; shape: IrShape }
  /**
   * Bound tests. `nearest`: visit the tests nearest bound first (the first of equal ones), while
   * the nearest left is closer than the best distance so far. `fixed`: each in turn, behind its own
   * test against the best so far (a culling style for comparison).
   */
  | { kind: 'tests'; order: CullStyle['order']; tests: CullTest[] };

/** Steps that run only where the distance to `slot`'s bound is below the best distance so far. */
export interface CullTest {
  slot: CullSlot;
  steps: CullStep[];
}

/** How one union is evaluated. */
export interface UnionPlan {
  /** Children without a bound (planes, infinite repetition) first, in order; then the bounded ones. */
  steps: CullStep[];
  /**
   * Whether lazy culling applies: the style asks for it and the union's value reaches the scene's
   * distance unchanged (through unions and materials only), where a group's bound distance may stand
   * for the group's (a lower bound stays one through a minimum, not through a subtraction or a rounding).
   */
  lazy: boolean;
}

/** One bound in `sg_B` from vec4 `index`: the sphere (or, with `box`, rounded box) enclosing `members` (in the union's frame). */
export interface CullSlot {
  index: number;
  members: IrShape[];
  box: boolean;
}

/** The number of `sg_B` vec4s the slots take. */
export function boundVec4s(slots: readonly CullSlot[]): number {
  const last = slots[slots.length - 1];
  return last ? last.index + (last.box ? 2 : 1) : 0;
}

/** Rough cost of one evaluation in units of a primitive, used to decide where a bound test pays. */
export function shapeCost(node: IrShape, memo = new Map<IrShape, number>()): number {
  const hit = memo.get(node);
  if (hit !== undefined) return hit;
  let c: number;
  switch (node.op) {
    case 'empty':
      c = 0;
      break;
    case 'primitive':
      c = node.def.category === 'fractals' ? 12 : 1;
      break;
    case 'domain':
    case 'material':
      c = 0.5 + shapeCost(node.child, memo);
      break;
    case 'combine':
      c = 0.5 + shapeCost(node.a, memo) + shapeCost(node.b, memo);
      break;
    case 'union':
      c = node.children.reduce((s, ch) => s + shapeCost(ch, memo), 0);
      break;
    // An instance costs what its expanded nodes cost, so that it is culled as they would be; a custom
    // shape's code is unknown: it counts as enough for a bound test of its own.
    case 'call':
      c = node.def.body.kind === 'graph' ? shapeCost(node.def.body.root, memo) : DEFAULT_CULL_STYLE.leafCost;
      break;
    case 'input':
      c = 1;
      break;
  }
  memo.set(node, c);
  return c;
}

/** A child or a group of children on the way to a plan: a cheap child (`open`) has no bound of its own. */
type Item =
  | { kind: 'open'; shape: IrShape }
  | { kind: 'leaf'; shape: IrShape; slot: CullSlot }
  | { kind: 'group'; slot: CullSlot; items: Item[] };

/** Builds the culling plan of one union, allocating slots from `slots`; `direct`: see UnionPlan.lazy. */
function planUnion(
  node: IrUnion,
  isBounded: (s: IrShape) => boolean,
  slots: CullSlot[],
  style: CullStyle,
  direct: boolean,
): UnionPlan {
  const always: IrShape[] = [];
  const bounded: IrShape[] = [];
  for (const c of node.children) (style.enabled && isBounded(c) ? bounded : always).push(c);
  const alloc = (members: IrShape[], box: boolean): CullSlot => {
    const slot = { index: boundVec4s(slots), members, box };
    slots.push(slot);
    return slot;
  };
  let items: Item[] = bounded.map((shape) =>
    shapeCost(shape) >= style.leafCost ? { kind: 'leaf', shape, slot: alloc([shape], false) } : { kind: 'open', shape },
  );
  // Group consecutive children under shared bounds (leafGroup, then fanout at a time) until few enough remain.
  for (let group = style.leafGroup; items.length > style.fanout; group = style.fanout) {
    const next: Item[] = [];
    for (let i = 0; i < items.length; i += group) {
      const chunk = items.slice(i, i + group);
      if (chunk.length === 1) next.push(chunk[0]);
      else next.push({ kind: 'group', slot: alloc(chunk.flatMap(membersOf), style.boxes), items: chunk });
    }
    items = next;
  }
  const steps: CullStep[] = [
    ...always.map((shape): CullStep => ({ kind: 'take', shape })),
    ...stepsOf(items, style.order),
  ];
  return { steps, lazy: style.lazy && direct };
}

/** The items' steps: the cheap children without a bound in order, then one step testing the others. */
function stepsOf(items: Item[], order: CullStyle['order']): CullStep[] {
  const steps: CullStep[] = [];
  const tests: CullTest[] = [];
  for (const item of items) {
    if (item.kind === 'open') steps.push({ kind: 'take', shape: item.shape });
    else
      tests.push({
        slot: item.slot,
        steps: item.kind === 'leaf' ? [{ kind: 'take', shape: item.shape }] : stepsOf(item.items, order),
      });
  }
  if (tests.length > 0) steps.push({ kind: 'tests', order, tests });
  return steps;
}

function membersOf(item: Item): IrShape[] {
  return item.kind === 'group' ? item.items.flatMap(membersOf) : [item.shape];
}

/** Culling plans for every union in a scene, with their shared slot list. */
export interface CullingPlan {
  plans: Map<IrUnion, UnionPlan>;
  slots: CullSlot[];
  style: CullStyle;
}

/** Plans culling for every union reachable from `root`, in a fixed walk order. */
export function planCulling(
  root: IrShape,
  isBounded: (s: IrShape) => boolean,
  style: CullStyle = DEFAULT_CULL_STYLE,
): CullingPlan {
  const plans = new Map<IrUnion, UnionPlan>();
  const slots: CullSlot[] = [];
  const direct = directUnions(root);
  const open = openShapes(root);
  const seen = new Set<IrShape>();
  const walk = (s: IrShape) => {
    if (seen.has(s)) return;
    seen.add(s);
    // A union that depends on the instance it is evaluated for (a definition's params or shape inputs)
    // has other bounds in each instance, while its code is one function shared by all of them, and
    // WebGL 1 cannot index sg_B by a function argument; so it is not culled (its children all taken,
    // the same distance). The instance as a whole is culled by its own bound in the unions around it,
    // and unions inside a definition that depend on nothing of the instance keep their bounds.
    if (s.op === 'union') plans.set(s, planUnion(s, isBounded, slots, open.has(s) ? NO_CULLING : style, direct.has(s)));
    childrenOf(s).forEach(walk);
    if (s.op === 'call' && s.def.body.kind === 'graph') walk(s.def.body.root);
  };
  walk(root);
  return { plans, slots, style };
}

const NO_CULLING: CullStyle = { ...DEFAULT_CULL_STYLE, enabled: false, lazy: false };

/** The unions whose value reaches the scene's distance unchanged: through unions and materials only. */
function directUnions(root: IrShape): Set<IrUnion> {
  const direct = new Set<IrUnion>();
  const mark = (s: IrShape) => {
    if (s.op === 'material') mark(s.child);
    else if (s.op === 'union' && !direct.has(s)) {
      direct.add(s);
      s.children.forEach(mark);
    }
  };
  mark(root);
  return direct;
}
