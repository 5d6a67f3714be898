import type { IrShape, IrUnion } from '../ir/types.js';
import type { CullSlot, CullStep, CullTest, UnionPlan } from '../plan/cullPlan.js';
import { glslFloat } from './format.js';
import type { FunctionWriter } from './writer.js';

/**
 * A union written as its culling plan's steps (plan/cullPlan.ts; evaluateIr in eval/cpu.ts runs the
 * same steps on the CPU), for emitGlsl.
 */

/** What the compile's scene shares with a union: library, baked bounds, and whether a loop was written. */
export interface UnionScene {
  library: Set<string>;
  /** With bake, the bounds inlined in place of `sg_B`. */
  baked: Float32Array | null;
  usesCullLoop: boolean;
}

/** What writing one union needs from the function being written. */
export interface UnionTarget {
  w: FunctionWriter<unknown>;
  scene: UnionScene;
  plan: UnionPlan;
  /** Writing sceneMaterial: the nearest child's material is kept too, and culling stays exact. */
  material: boolean;
  /** A child to leave out (the ground plane, in sdObjects). */
  leaveOut: IrShape | null;
  /** Writes a child's code at the union's point: its distance and material expressions. */
  evaluate(child: IrShape): { d: string; m: string };
}

/** One union being written: its point, result variables and lazy flag. */
interface UnionContext {
  t: UnionTarget;
  u: IrUnion;
  p: string;
  d: string;
  m: string;
  lazy: boolean;
}

/** Writes union `u` at point `p`; returns its distance and material variables. */
export function writeUnion(t: UnionTarget, u: IrUnion, p: string): { d: string; m: string } {
  const d = t.w.fresh('d');
  const m = t.material ? t.w.fresh('m') : 'sg_defaultMaterial';
  t.w.line(`float ${d} = 1e10;`, u.id);
  if (t.material) t.w.line(`SgMaterial ${m} = sg_defaultMaterial;`, u.id);
  // Lazy (the outer unions' distance functions): a picked group farther than sg_lazyFloor and than
  // sg_lazy times its size is not entered; its bound distance stands for it, which is no more than
  // the distance to anything in it, and ends the loop (see common.glsl; off unless a template
  // sets sg_lazy, so the CPU evaluator and exported snippets are exact).
  writeSteps({ t, u, p, d, m, lazy: !t.material && t.plan.lazy }, t.plan.steps);
  return { d, m };
}

function writeSteps(c: UnionContext, steps: readonly CullStep[]): void {
  for (const step of steps) {
    if (step.kind === 'take') take(c, step.shape);
    // A lone bound is a plain test; two or more are visited by a loop that picks the nearest
    // unvisited one each time, so that every child's code is written once.
    else if (step.order === 'fixed' || step.tests.length === 1) step.tests.forEach((test) => writeTest(c, test));
    else writeNearestLoop(c, step.tests);
  }
}

/** Keeps `child` where it is nearer than the best so far. */
function take(c: UnionContext, child: IrShape): void {
  const { t, u, d, m } = c;
  if (child === t.leaveOut) return;
  const r = t.evaluate(child);
  if (!t.material) t.w.line(`${d} = min(${d}, ${r.d});`, u.id);
  else t.w.line(`if (${r.d} < ${d}) { ${d} = ${r.d}; ${m} = ${r.m}; }`, u.id);
}

/** A test's steps in a scope of their own: what they declare is not visible after the test. */
function writeBody(c: UnionContext, test: CullTest): void {
  c.t.w.scope(() => writeSteps(c, test.steps));
}

function writeTest(c: UnionContext, test: CullTest): void {
  c.t.w.block(`if (${boundDistance(c, test.slot)} < ${c.d}) {`, c.u.id, () => writeBody(c, test));
}

/** Visits the tests nearest bound first until the nearest left is no closer than the best so far. */
function writeNearestLoop(c: UnionContext, tests: readonly CullTest[]): void {
  const { t, u, d } = c;
  const w = t.w;
  const near = tests.map((test) => {
    const name = w.fresh('c');
    w.line(`float ${name} = ${boundDistance(c, test.slot)};`, u.id);
    return name;
  });
  const k = w.fresh('k');
  const nearest = w.fresh('n');
  w.block(`for (int ${k} = SG_ZERO; ${k} < ${tests.length}; ${k}++) {`, u.id, () => {
    w.line(`float ${nearest} = ${near.reduce((a, b) => `min(${a}, ${b})`)};`, u.id);
    w.line(`if (!(${nearest} < ${d})) break;`, u.id);
    tests.forEach((test, i) => {
      const last = i === tests.length - 1;
      w.line(`${i === 0 ? '' : '} else '}${last ? '{' : `if (${nearest} == ${near[i]}) {`}`, u.id);
      w.indented(() => {
        w.line(`${near[i]} = 1e20;`, u.id);
        if (c.lazy) {
          const far = `${nearest} > sg_lazyFloor && ${nearest} > sg_lazy * ${boundSize(c, test.slot)}`;
          w.block(`if (${far}) ${d} = min(${d}, ${nearest}); else {`, u.id, () => writeBody(c, test));
        } else writeBody(c, test);
      });
    });
    w.line('}', u.id);
  });
  t.scene.usesCullLoop = true;
}

/** `sg_B[index]` as GLSL, or its baked value: xyz or w. */
function bound(c: UnionContext, index: number, part: 'xyz' | 'w'): string {
  const baked = c.t.scene.baked;
  if (!baked) return `sg_B[${index}].${part}`;
  const o = index * 4;
  return part === 'w'
    ? glslFloat(baked[o + 3])
    : `vec3(${glslFloat(baked[o])}, ${glslFloat(baked[o + 1])}, ${glslFloat(baked[o + 2])})`;
}

/**
 * Distance from the union's point to a slot's bound (a lower bound on the distance to what it
 * encloses): to a sphere, or to a rounded box, as sdBox less the rounding (Quilez, "Distance functions").
 */
function boundDistance(c: UnionContext, { index: i, box }: CullSlot): string {
  if (!box) return `length(${c.p} - ${bound(c, i, 'xyz')}) - ${bound(c, i, 'w')}`;
  c.t.scene.library.add('sdBox');
  return `sdBox(${c.p} - ${bound(c, i, 'xyz')}, ${bound(c, i + 1, 'xyz')}) - ${bound(c, i, 'w')}`;
}

/** The size of a slot's bound: a sphere's radius, a rounded box's half diagonal plus rounding. */
function boundSize(c: UnionContext, { index: i, box }: CullSlot): string {
  return bound(c, box ? i + 1 : i, 'w');
}
