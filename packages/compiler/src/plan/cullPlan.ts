import type { IrShape, IrUnion } from '../ir/types.js';
import { DEFAULT_CULL_STYLE, type CullStyle } from '../types.js';

/**
 * A static plan for culling a union's children by bounds. It depends only on structure (child order
 * and kinds), never on param values, so a value change never changes the shader. A costly child
 * alone is bounded by a sphere (one `sg_B` vec4: centre, radius); a group of children by a rounded
 * box (two: centre and rounding radius, then half extents), which hugs flat or long layouts that a
 * sphere would enclose with mostly empty space. Bound values live in `sg_B`, recomputed on the CPU
 * by `packUniforms`. `slot` is the item's bound.
 */
export type CullItem = { kind: 'leaf'; shape: IrShape; slot: CullSlot | null } | { kind: 'group'; slot: CullSlot; items: CullItem[] };

export interface UnionPlan {
  /** Children without a bound (planes, infinite repetition): always evaluated, first. */
  always: IrShape[];
  items: CullItem[];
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
  }
  memo.set(node, c);
  return c;
}

/** Builds the culling plan of one union, allocating slots from `slots`. */
export function planUnion(node: IrUnion, isBounded: (s: IrShape) => boolean, slots: CullSlot[], style: CullStyle = DEFAULT_CULL_STYLE): UnionPlan {
  const always: IrShape[] = [];
  const bounded: IrShape[] = [];
  for (const c of node.children) (style.enabled && isBounded(c) ? bounded : always).push(c);
  const alloc = (members: IrShape[], box: boolean): CullSlot => {
    const slot = { index: boundVec4s(slots), members, box };
    slots.push(slot);
    return slot;
  };
  let items: CullItem[] = bounded.map((shape) => ({ kind: 'leaf', shape, slot: shapeCost(shape) >= style.leafCost ? alloc([shape], false) : null }));
  // Group consecutive children under shared bounds (leafGroup, then fanout at a time) until few enough remain.
  for (let group = style.leafGroup; items.length > style.fanout; group = style.fanout) {
    const next: CullItem[] = [];
    for (let i = 0; i < items.length; i += group) {
      const chunk = items.slice(i, i + group);
      if (chunk.length === 1) next.push(chunk[0]);
      else next.push({ kind: 'group', slot: alloc(chunk.flatMap(membersOf), style.boxes), items: chunk });
    }
    items = next;
  }
  return { always, items };
}

function membersOf(item: CullItem): IrShape[] {
  return item.kind === 'leaf' ? [item.shape] : item.items.flatMap(membersOf);
}

/** Culling plans for every union in a scene, with their shared slot list. */
export interface CullingPlan {
  plans: Map<IrUnion, UnionPlan>;
  slots: CullSlot[];
  style: CullStyle;
}

/** Plans culling for every union reachable from `root`, in a fixed walk order. */
export function planCulling(root: IrShape, isBounded: (s: IrShape) => boolean, style: CullStyle = DEFAULT_CULL_STYLE): CullingPlan {
  const plans = new Map<IrUnion, UnionPlan>();
  const slots: CullSlot[] = [];
  const seen = new Set<IrShape>();
  const walk = (s: IrShape) => {
    if (seen.has(s)) return;
    seen.add(s);
    if (s.op === 'union') {
      plans.set(s, planUnion(s, isBounded, slots, style));
      s.children.forEach(walk);
    } else if (s.op === 'domain' || s.op === 'material') walk(s.child);
    else if (s.op === 'combine') {
      walk(s.a);
      walk(s.b);
    }
  };
  walk(root);
  return { plans, slots, style };
}
