import type { Diagnostic, SceneDocument, Vec3 } from '@sdfgraph/graph';
import { compileProgram } from './compile.js';
import { findGround } from './plan/ground.js';
import type { IrShape } from './ir/types.js';
import type { MaterialValue, Sphere } from './kinds/types.js';
import { DEFAULT_MATERIAL } from './eval/cpu.js';
import { enterCall, envFrom, namedArgs, resolveArgs, type Env } from './plan/env.js';
import { childrenOf } from './ir/walk.js';
import { mix } from './math/glslMath.js';
import { shapeBound, shapeLipschitz } from './plan/shapeInfo.js';

/** The material as sceneMaterial returns it (MaterialValue: colour, reflectivity, roughness, metalness, emission). */
export type Material = MaterialValue;

/**
 * A scene's distance field as plain functions of (x, y, z), for code that samples it millions of
 * times (meshing). Every argument is resolved once, for one time, when the field is built.
 */
export interface SceneField {
  /** The signed distance at (x, y, z); the same value as SceneEvaluator.distance. */
  distance(x: number, y: number, z: number): number;
  /** The material (colour, reflectivity, roughness, metalness, emission) at (x, y, z); the same blend as SceneEvaluator.sample. */
  material(x: number, y: number, z: number): Material;
  /** Bounding sphere of what `distance` describes; null when it is unbounded. */
  bound: Sphere | null;
  /** Upper bound of |grad distance| (1 for exact distances), not clamped as the march's step is. */
  lipschitz: number;
  /** Whether a ground plane was split off (see `objectsOnly`). */
  groundRemoved: boolean;
}

/** Options of createSceneField. */
export interface SceneFieldOptions {
  /** Leave out the ground plane that the compiler splits off (ground.ts), as a 3D print wants. */
  objectsOnly?: boolean;
}

type Dist = (x: number, y: number, z: number) => number;
type Mat = (x: number, y: number, z: number) => { d: number; m: Material };

/**
 * Builds a scene's field as closures over its lowered IR (no per-point argument resolution, maps
 * or culling bookkeeping, which the SceneEvaluator repeats at every point: about 10x faster).
 * Culling only skips children that cannot be nearest, so a plain minimum gives the same distance.
 * Returns the compiler's diagnostics when the document is invalid.
 *
 * @example
 * const f = createSceneField(doc, 0, { objectsOnly: true });
 * if (f.ok) console.log(f.value.distance(0, 1, 0));
 */
export function createSceneField(
  doc: unknown,
  time = 0,
  options: SceneFieldOptions = {},
): { ok: true; value: SceneField } | { ok: false; diagnostics: Diagnostic[] } {
  const program = compileProgram(doc, { target: 'snippet' });
  if (!program.result.ok) return { ok: false, diagnostics: program.result.diagnostics };
  const env = envFrom(doc as SceneDocument, time);
  const ground = options.objectsOnly ? findGround(program.ir.root) : null;
  const root: IrShape = ground ? ground.objects : program.ir.root;
  const bound = shapeBound(root, env);
  const shared = sharedShapes(root);
  return {
    ok: true,
    value: {
      distance: distanceOf(root, env, { fns: new Map(), shared }),
      material: (
        (m) => (x: number, y: number, z: number) =>
          m(x, y, z).m
      )(materialOf(root, env, { fns: new Map(), shared })),
      bound: bound && bound.radius >= 0 ? bound : null,
      lipschitz: shapeLipschitz(root, env),
      groundRemoved: ground !== null,
    },
  };
}

/**
 * A shape shared by several parents is evaluated once per point, as evaluateIr does: its closure
 * keeps the last point and result (parents call it with the same point one after the other).
 */
function cachedLast<T>(f: (x: number, y: number, z: number) => T): (x: number, y: number, z: number) => T {
  let lx = NaN;
  let ly = NaN;
  let lz = NaN;
  let last: T;
  return (x, y, z) => {
    if (x !== lx || y !== ly || z !== lz) {
      last = f(x, y, z);
      lx = x;
      ly = y;
      lz = z;
    }
    return last;
  };
}

/**
 * Closures built so far, and the shapes that more than one parent refers to. Inside an instance's body
 * the closures are the instance's own (`outer`: those of where the instance sits, for its shape inputs).
 */
interface Made<F> {
  fns: Map<IrShape, F>;
  shared: ReadonlySet<IrShape>;
  outer?: Made<F>;
}

function distanceOf(s: IrShape, env: Env, made: Made<Dist>): Dist {
  let f = made.fns.get(s);
  if (!f) {
    f = buildDistance(s, env, made);
    if (made.shared.has(s)) f = cachedLast(f);
    made.fns.set(s, f);
  }
  return f;
}

function buildDistance(s: IrShape, env: Env, made: Made<Dist>): Dist {
  switch (s.op) {
    case 'empty':
      return () => 1e10;
    case 'primitive': {
      const a = resolveArgs(s.args, env);
      const cpu = s.def.cpu;
      return (x, y, z) => cpu([x, y, z], a);
    }
    case 'domain': {
      const a = resolveArgs(s.args, env);
      const child = distanceOf(s.child, env, made);
      const point = s.def.point?.cpu;
      const dist = s.def.distance?.cpu;
      const at: Dist = point
        ? (x, y, z) => {
            const q = point([x, y, z], a);
            return child(q[0], q[1], q[2]);
          }
        : child;
      return dist ? (x, y, z) => dist(at(x, y, z), [x, y, z], a) : at;
    }
    case 'material':
      return distanceOf(s.child, env, made);
    case 'combine': {
      const a = resolveArgs(s.args, env);
      const da = distanceOf(s.a, env, made);
      const db = distanceOf(s.b, env, made);
      const cpu = s.def.cpu;
      return (x, y, z) => cpu(da(x, y, z), db(x, y, z), a);
    }
    case 'call': {
      const inner = enterCall(s, env);
      const body = s.def.body;
      if (body.kind === 'graph')
        return distanceOf(body.root, inner, { fns: new Map(), shared: made.shared, outer: made });
      const args = namedArgs(inner);
      const inputs = s.inputs.map((input) => {
        const d = distanceOf(input, env, made);
        return (q: Vec3) => d(q[0], q[1], q[2]);
      });
      const cpu = body.shape.cpu;
      return (x, y, z) => cpu([x, y, z], args, inputs);
    }
    case 'input':
      return distanceOf(env.frame!.call.inputs[s.index], env.frame!.parent, made.outer!);
    case 'union': {
      const children = s.children.map((c) => distanceOf(c, env, made));
      return (x, y, z) => {
        let best = 1e10;
        for (let i = 0; i < children.length; i++) {
          const d = children[i](x, y, z);
          if (d < best) best = d;
        }
        return best;
      };
    }
  }
}

function materialOf(s: IrShape, env: Env, made: Made<Mat>): Mat {
  let f = made.fns.get(s);
  if (!f) {
    f = buildMaterial(s, env, made);
    if (made.shared.has(s)) f = cachedLast(f);
    made.fns.set(s, f);
  }
  return f;
}

/** The shapes reached from more than one parent (the IR is a DAG). */
function sharedShapes(root: IrShape): ReadonlySet<IrShape> {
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
    if (s.op === 'call' && s.def.body.kind === 'graph') stack.push(s.def.body.root);
  }
  return shared;
}

/** As evaluateIr: materials replace, combines blend by their weight, unions take the nearest child's. */
function buildMaterial(s: IrShape, env: Env, made: Made<Mat>): Mat {
  switch (s.op) {
    case 'empty':
      return () => ({ d: 1e10, m: DEFAULT_MATERIAL });
    case 'primitive': {
      const d = buildDistance(s, env, { fns: new Map(), shared: new Set() });
      return (x, y, z) => ({ d: d(x, y, z), m: DEFAULT_MATERIAL });
    }
    case 'domain': {
      const a = resolveArgs(s.args, env);
      const child = materialOf(s.child, env, made);
      const point = s.def.point?.cpu;
      const dist = s.def.distance?.cpu;
      return (x, y, z) => {
        const q: Vec3 = point ? point([x, y, z], a) : [x, y, z];
        const r = child(q[0], q[1], q[2]);
        return dist ? { d: dist(r.d, [x, y, z], a), m: r.m } : r;
      };
    }
    case 'material': {
      const m = s.def.cpu(resolveArgs(s.args, env));
      // Inside an instance, the child may reach the instance's shape inputs, whose closures are materials here.
      if (made.outer) {
        const inner = materialOf(s.child, env, made);
        return (x, y, z) => ({ d: inner(x, y, z).d, m });
      }
      const child = distanceOf(s.child, env, { fns: new Map(), shared: sharedShapes(s.child) });
      return (x, y, z) => ({ d: child(x, y, z), m });
    }
    case 'call': {
      const inner = enterCall(s, env);
      const body = s.def.body;
      if (body.kind === 'graph')
        return materialOf(body.root, inner, { fns: new Map(), shared: made.shared, outer: made });
      const d = buildDistance(s, env, { fns: new Map(), shared: new Set() });
      return (x, y, z) => ({ d: d(x, y, z), m: DEFAULT_MATERIAL });
    }
    case 'input':
      return materialOf(env.frame!.call.inputs[s.index], env.frame!.parent, made.outer!);
    case 'combine': {
      const a = resolveArgs(s.args, env);
      const ma = materialOf(s.a, env, made);
      const mb = materialOf(s.b, env, made);
      const { cpu, blend } = s.def;
      return (x, y, z) => {
        const ra = ma(x, y, z);
        const rb = mb(x, y, z);
        const t = blend.cpu(ra.d, rb.d, a);
        return { d: cpu(ra.d, rb.d, a), m: ra.m.map((c, i) => mix(c, rb.m[i], t)) as Material };
      };
    }
    case 'union': {
      const children = s.children.map((c) => materialOf(c, env, made));
      return (x, y, z) => {
        let best = { d: 1e10, m: DEFAULT_MATERIAL };
        for (const c of children) {
          const r = c(x, y, z);
          if (r.d < best.d) best = r;
        }
        return best;
      };
    }
  }
}
