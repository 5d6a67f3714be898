import type { Vec3 } from '@sdfgraph/graph';
import { boxDistance, length, mix, sub } from '../math/glslMath.js';
import type { CullingPlan, CullSlot, CullStep, CullTest } from '../plan/cullPlan.js';
import type { IrShape, IrValue } from '../ir/types.js';
import type { MaterialValue } from '../kinds/types.js';
import { resolveArgs, type Env } from '../plan/env.js';

/** The default material of shapes without a Material node (MaterialValue's order); matches sg_defaultMaterial. */
export const DEFAULT_MATERIAL: MaterialValue = [0.8, 0.8, 0.8, 0, 0.5, 0, 0, 0, 0];

/** What one CPU evaluation returns. */
export interface CpuSample {
  d: number;
  material: MaterialValue;
  /** The primitive that produced the nearest surface (for picking). */
  node: string | null;
}

/** What an empty input or a union before its first child gives: far away, default material. */
const nothing = (): CpuSample => ({ d: 1e10, material: DEFAULT_MATERIAL, node: null });

/**
 * Evaluates a lowered scene at a point with the same maths, branches and culling as the emitted GLSL.
 * `bounds` holds the culling bounds (packBounds: 4 floats a sphere, 8 a rounded box) for the same environment; `counter`, when
 * given, counts the primitive evaluations the culling let through (each shape once per point it is evaluated at).
 */
export function evaluateIr(
  root: IrShape,
  culling: CullingPlan,
  bounds: Float32Array,
  env: Env,
  p: Vec3,
  counter?: { primitives: number },
): CpuSample {
  const argsMemo = new Map<IrShape, Record<string, number | Vec3>>();
  const argsOf = (s: IrShape & { args: Record<string, IrValue> }) => {
    let a = argsMemo.get(s);
    if (!a) {
      a = resolveArgs(s.args, env);
      argsMemo.set(s, a);
    }
    return a;
  };
  // The IR is a DAG: a shape shared by several parents (a smooth union taking one node on both
  // inputs) would be evaluated once per path, 2^n for a chain of n. A shared shape is evaluated once
  // per point instead, as emitGlsl writes it once per point expression. A domain node makes one new
  // point per point it is given, so a point's identity stands for its value along every path.
  const shared = sharedShapes(root);
  const done = new Map<IrShape, Map<Vec3, CpuSample>>();
  const evalShape = (s: IrShape, q: Vec3): CpuSample => {
    if (!shared.has(s)) return evalUncached(s, q);
    let atShape = done.get(s);
    if (!atShape) done.set(s, (atShape = new Map()));
    let r = atShape.get(q);
    if (!r) atShape.set(q, (r = evalUncached(s, q)));
    return r;
  };
  const evalUncached = (s: IrShape, q: Vec3): CpuSample => {
    switch (s.op) {
      case 'empty':
        return nothing();
      case 'primitive':
        if (counter) counter.primitives++;
        return { d: s.def.cpu(q, argsOf(s)), material: DEFAULT_MATERIAL, node: s.id };
      case 'domain': {
        const args = argsOf(s);
        const child = evalShape(s.child, s.def.point ? s.def.point.cpu(q, args) : q);
        return s.def.distance ? { ...child, d: s.def.distance.cpu(child.d, q, args) } : child;
      }
      case 'material': {
        const child = evalShape(s.child, q);
        return { ...child, material: s.def.cpu(argsOf(s)) };
      }
      case 'combine': {
        const a = evalShape(s.a, q);
        const b = evalShape(s.b, q);
        const args = argsOf(s);
        const t = s.def.blend.cpu(a.d, b.d, args);
        const material = a.material.map((c, i) => mix(c, b.material[i], t)) as CpuSample['material'];
        return { d: s.def.cpu(a.d, b.d, args), material, node: t > 0.5 ? b.node : a.node };
      }
      case 'union': {
        const best = { sample: nothing() };
        runSteps(culling.plans.get(s)!.steps, q, bounds, best, (child) => evalShape(child, q));
        return best.sample;
      }
    }
  };
  return evalShape(root, p);
}

/**
 * Runs a union's culling steps at `q` as emitGlsl writes them (plan/cullPlan.ts): each child taken
 * where it is nearer than the best so far, bound tests nearest first (the first of equal ones) while
 * the nearest is closer than the best, or in their order for the fixed style.
 */
function runSteps(
  steps: readonly CullStep[],
  q: Vec3,
  bounds: Float32Array,
  best: { sample: CpuSample },
  evaluate: (s: IrShape) => CpuSample,
): void {
  for (const step of steps) {
    if (step.kind === 'take') {
      const r = evaluate(step.shape);
      if (r.d < best.sample.d) best.sample = r;
    } else if (step.order === 'fixed') {
      for (const test of step.tests)
        if (boundDistance(q, bounds, test.slot) < best.sample.d) runSteps(test.steps, q, bounds, best, evaluate);
    } else {
      const tested = step.tests.map((test): { test: CullTest; near: number } => ({
        test,
        near: boundDistance(q, bounds, test.slot),
      }));
      for (let k = 0; k < tested.length; k++) {
        let next = 0;
        for (let i = 1; i < tested.length; i++) if (tested[i].near < tested[next].near) next = i;
        if (!(tested[next].near < best.sample.d)) break;
        tested[next].near = Infinity;
        runSteps(tested[next].test.steps, q, bounds, best, evaluate);
      }
    }
  }
}

/** The distance from `q` to a slot's bound in `bounds`: a sphere, or for a group a rounded box (see cullPlan.ts). */
function boundDistance(q: Vec3, bounds: Float32Array, { index, box }: CullSlot): number {
  const o = index * 4;
  const rel = sub(q, [bounds[o], bounds[o + 1], bounds[o + 2]]);
  if (!box) return length(rel) - bounds[o + 3];
  return boxDistance(rel, [bounds[o + 4], bounds[o + 5], bounds[o + 6]]) - bounds[o + 3];
}

/** The shapes of each lowered scene that more than one parent refers to (worked out once per scene). */
const sharedByRoot = new WeakMap<IrShape, ReadonlySet<IrShape>>();

function sharedShapes(root: IrShape): ReadonlySet<IrShape> {
  const known = sharedByRoot.get(root);
  if (known) return known;
  const seen = new Set<IrShape>();
  const shared = new Set<IrShape>();
  const stack = [root];
  while (stack.length > 0) {
    const s = stack.pop()!;
    if (seen.has(s)) {
      shared.add(s);
      continue;
    }
    seen.add(s);
    if (s.op === 'domain' || s.op === 'material') stack.push(s.child);
    else if (s.op === 'combine') stack.push(s.a, s.b);
    else if (s.op === 'union') for (const c of s.children) stack.push(c);
  }
  sharedByRoot.set(root, shared);
  return shared;
}
