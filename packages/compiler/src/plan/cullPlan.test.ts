import { describe, expect, it } from 'vitest';
import type { GraphEdge, GraphNode, SceneDocument, Vec3 } from '@sdfgraph/graph';
import { compileProgram } from '../compile.js';
import { evaluateIr } from '../eval/cpu.js';
import type { IrShape, IrUnion } from '../ir/types.js';
import type { CullStyle } from '../types.js';
import type { CullStep } from './cullPlan.js';
import { envFrom } from './env.js';
import { packBounds } from './pack.js';

const node = (id: string, kind: string, params: GraphNode['params'] = {}): GraphNode => ({
  id,
  kind,
  params,
  position: { x: 0, y: 0 },
});
const edge = (from: string, to: string, port: string): GraphEdge => ({
  from: { node: from, port: 'out' },
  to: { node: to, port },
});

/**
 * One union of a ground plane, six cheap moved spheres and a costly Menger sponge, in that order
 * (with `carved`, behind a subtraction, so that its value no longer reaches the scene unchanged).
 */
function scene(carved = false): SceneDocument {
  const nodes = [
    node('ground', 'sdf.plane', { normal: [0, 1, 0], offset: -10 }),
    node('u', 'op.unionN'),
    node('out', 'scene.output'),
  ];
  const edges: GraphEdge[] = [edge('ground', 'u', 'shapes')];
  for (let i = 0; i < 6; i++) {
    nodes.push(node(`s${i}`, 'sdf.sphere', { radius: 0.3 }), node(`t${i}`, 'domain.translate', { offset: [i, 0, 0] }));
    edges.push(edge(`s${i}`, `t${i}`, 'shape'), edge(`t${i}`, 'u', 'shapes'));
  }
  nodes.push(node('sponge', 'fractal.menger', { iterations: 2, size: 0.5 }));
  edges.push(edge('sponge', 'u', 'shapes'));
  if (carved) {
    nodes.push(node('hole', 'sdf.sphere', { radius: 0.1 }), node('cut', 'op.subtraction'));
    edges.push(edge('u', 'cut', 'a'), edge('hole', 'cut', 'b'), edge('cut', 'out', 'shape'));
  } else edges.push(edge('u', 'out', 'shape'));
  return { format: 'sdfgraph', version: 1, name: 'plan', nodes, edges, output: 'out' };
}

function compiled(doc: SceneDocument, culling: Partial<CullStyle> = {}) {
  const program = compileProgram(doc, { target: 'snippet', culling });
  if (!program.result.ok) throw new Error(JSON.stringify(program.result.diagnostics));
  return program;
}

function rootUnion(root: IrShape): IrUnion {
  let s = root;
  while (s.op !== 'union') {
    if (s.op === 'combine') s = s.a;
    else if (s.op === 'domain' || s.op === 'material') s = s.child;
    else throw new Error(`no union under ${s.op}`);
  }
  return s;
}

/** The steps as text: `take <node>`, and a test as `<order> @<slot> [...]`. */
function describeSteps(steps: readonly CullStep[]): string[] {
  return steps.map((step) =>
    step.kind === 'take'
      ? `take ${step.shape.id}`
      : `${step.order} ${step.tests.map((t) => `@${t.slot.index} [${describeSteps(t.steps).join(', ')}]`).join(' ')}`,
  );
}

describe('planCulling', () => {
  it('orders a union: unbounded children first, then bound tests; cheap children share group bounds, costly ones get their own', () => {
    const { ir, culling } = compiled(scene());
    const plan = culling.plans.get(rootUnion(ir.root))!;
    // Seven bounded children, more than the fanout of 4: groups of four (rounded boxes, two vec4s each);
    // the sponge (a fractal) is costly enough for its own sphere, allocated first.
    expect(describeSteps(plan.steps)).toEqual([
      'take ground',
      'nearest @1 [take t0, take t1, take t2, take t3] @3 [take t4, take t5, nearest @0 [take sponge]]',
    ]);
    expect(culling.slots.map((s) => [s.index, s.box, s.members.map((m) => m.id).join(' ')])).toEqual([
      [0, false, 'sponge'],
      [1, true, 't0 t1 t2 t3'],
      [3, true, 't4 t5 sponge'],
    ]);
    expect(plan.lazy).toBe(true);
  });

  it('takes the order and the laziness from the style, and lazy culling only where the distance reaches the scene unchanged', () => {
    const fixed = compiled(scene(), { order: 'fixed' });
    expect(describeSteps(fixed.culling.plans.get(rootUnion(fixed.ir.root))!.steps)[1]).toMatch(
      /^fixed @1 \[.*fixed @0 \[take sponge\]\]$/,
    );
    const exact = compiled(scene(), { lazy: false });
    expect(exact.culling.plans.get(rootUnion(exact.ir.root))!.lazy).toBe(false);
    // Behind a subtraction a group's bound distance is no lower bound of the result's.
    const carved = compiled(scene(true));
    expect(carved.culling.plans.get(rootUnion(carved.ir.root))!.lazy).toBe(false);
    const off = compiled(scene(), { enabled: false });
    expect(describeSteps(off.culling.plans.get(rootUnion(off.ir.root))!.steps)).toEqual([
      'take ground',
      'take t0',
      'take t1',
      'take t2',
      'take t3',
      'take t4',
      'take t5',
      'take sponge',
    ]);
  });

  it('is walked by the CPU evaluator in the order the GLSL takes: the fixed style tests each bound in turn', () => {
    // Near the last sphere: nearest-first visits its group first and skips the other one; the fixed
    // order enters the first group too, since nothing is near yet when its test runs.
    const p: Vec3 = [5, 0.5, 0];
    const counts = (style: Partial<CullStyle>) => {
      const { ir, culling } = compiled(scene(), style);
      const env = envFrom(scene(), 0);
      const counter = { primitives: 0 };
      const d = evaluateIr(ir.root, culling, packBounds(culling, env), env, p, counter).d;
      return { d, primitives: counter.primitives };
    };
    const nearest = counts({ lazy: false });
    const fixed = counts({ order: 'fixed', lazy: false });
    const none = counts({ enabled: false });
    expect(nearest.d).toBeCloseTo(0.2, 6);
    expect([fixed.d, none.d]).toEqual([nearest.d, nearest.d]);
    // ground + t4, t5 (and the sponge, whose own bound is not nearer than t5): nearest first.
    expect(nearest.primitives).toBe(3);
    // The fixed order also evaluates the first group's four spheres.
    expect(fixed.primitives).toBe(7);
    expect(none.primitives).toBe(8);
  });
});
