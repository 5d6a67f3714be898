import type { Vec3 } from '@sdfgraph/graph';
import { boxDistance, length, mix, sub } from '../math/glslMath.js';
import type { CullingPlan, CullSlot, CullStep, CullTest } from '../plan/cullPlan.js';
import type { IrShape, IrValue } from '../ir/types.js';
import { childrenOf } from '../ir/walk.js';
import type { MaterialValue } from '../kinds/types.js';
import { enterCall, namedArgs, resolveArgs, type Env } from '../plan/env.js';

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
  // Arguments and shared results are remembered per environment: inside a definition's body the same
  // IR node has other params in each instance (see enterCall).
  const argsMemo = new Map<Env, Map<IrShape, Record<string, number | Vec3>>>();
  const argsOf = (s: IrShape & { args: Record<string, IrValue> }, e: Env) => {
    let atEnv = argsMemo.get(e);
    if (!atEnv) argsMemo.set(e, (atEnv = new Map()));
    let a = atEnv.get(s);
    if (!a) {
      a = resolveArgs(s.args, e);
      atEnv.set(s, a);
    }
    return a;
  };
  // The IR is a DAG: a shape shared by several parents (a smooth union taking one node on both
  // inputs) would be evaluated once per path, 2^n for a chain of n. A shared shape is evaluated once
  // per point instead, as emitGlsl writes it once per point expression. A domain node makes one new
  // point per point it is given, so a point's identity stands for its value along every path.
  const shared = sharedShapes(root);
  const done = new Map<Env, Map<IrShape, Map<Vec3, CpuSample>>>();
  const evalShape = (s: IrShape, q: Vec3, e: Env): CpuSample => {
    if (!shared.has(s)) return evalUncached(s, q, e);
    let atEnv = done.get(e);
    if (!atEnv) done.set(e, (atEnv = new Map()));
    let atShape = atEnv.get(s);
    if (!atShape) atEnv.set(s, (atShape = new Map()));
    let r = atShape.get(q);
    if (!r) atShape.set(q, (r = evalUncached(s, q, e)));
    return r;
  };
  const evalUncached = (s: IrShape, q: Vec3, e: Env): CpuSample => {
    switch (s.op) {
      case 'empty':
        return nothing();
      case 'primitive':
        if (counter) counter.primitives++;
        // Inside an instance, a hit picks the instance node of the scene graph (Frame.pick).
        return { d: s.def.cpu(q, argsOf(s, e)), material: DEFAULT_MATERIAL, node: e.frame ? e.frame.pick : s.id };
      case 'domain': {
        const args = argsOf(s, e);
        const child = evalShape(s.child, s.def.point ? s.def.point.cpu(q, args) : q, e);
        return s.def.distance ? { ...child, d: s.def.distance.cpu(child.d, q, args) } : child;
      }
      case 'material': {
        const child = evalShape(s.child, q, e);
        return { ...child, material: s.def.cpu(argsOf(s, e)) };
      }
      case 'combine': {
        const a = evalShape(s.a, q, e);
        const b = evalShape(s.b, q, e);
        const args = argsOf(s, e);
        const t = s.def.blend.cpu(a.d, b.d, args);
        const material = a.material.map((c, i) => mix(c, b.material[i], t)) as CpuSample['material'];
        return { d: s.def.cpu(a.d, b.d, args), material, node: t > 0.5 ? b.node : a.node };
      }
      case 'union': {
        const best = { sample: nothing() };
        runSteps(culling.plans.get(s)!.steps, q, bounds, best, (child) => evalShape(child, q, e));
        return best.sample;
      }
      case 'call': {
        const inner = enterCall(s, e);
        const body = s.def.body;
        if (body.kind === 'graph') return evalShape(body.root, q, inner);
        if (counter) counter.primitives++;
        const inputs = s.inputs.map((input) => (x: Vec3) => evalShape(input, x, e).d);
        return { d: body.shape.cpu(q, namedArgs(inner), inputs), material: DEFAULT_MATERIAL, node: inner.frame!.pick };
      }
      // A shape input is what feeds the instance, evaluated where the instance sits.
      case 'input': {
        const frame = e.frame!;
        return evalShape(frame.call.inputs[s.index], q, frame.parent);
      }
    }
  };
  return evalShape(root, p, env);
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
    stack.push(...childrenOf(s));
    // A definition's body is reached once per instance: its nodes count as shared by then.
    if (s.op === 'call' && s.def.body.kind === 'graph') stack.push(s.def.body.root);
  }
  sharedByRoot.set(root, shared);
  return shared;
}
