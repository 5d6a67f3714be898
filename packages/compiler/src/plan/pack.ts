import type { SceneDocument } from '@sdfgraph/graph';
import { encloseAll, roundedBoxAround } from '../math/bounds.js';
import { boundVec4s, type CullingPlan } from './cullPlan.js';
import { envFrom, resolveValue, type Env } from './env.js';
import { shapeBound, shapeLipschitz } from './shapeInfo.js';
import { findGround } from './ground.js';
import type { IrScene, IrShape } from '../ir/types.js';
import type { Bound, Sphere } from '../kinds/types.js';
import type { PackedUniforms } from '../types.js';

/** Largest Lipschitz bound honoured; beyond it the march would crawl, so it is clamped. */
const MAX_LIPSCHITZ = 20;

/**
 * Computes the culling bounds of every slot in the given environment: a sphere as centre and radius
 * (4 floats), a rounded box as centre and rounding radius, then half extents and size (half diagonal
 * plus rounding, for lazy culling: 8 floats).
 */
export function packBounds(culling: CullingPlan, env: Env): Float32Array {
  const out = new Float32Array(Math.max(1, boundVec4s(culling.slots)) * 4);
  const memo = new Map<IrShape, Bound>();
  // Grown a little against float32 rounding in the shader, relative to the bound's extent.
  const pad = (r: number, extent = r) => r + extent * 1e-5 + 1e-5;
  for (const slot of culling.slots) {
    const members = slot.members.map((m) => shapeBound(m, env, memo)).filter((x) => !x || x.radius >= 0);
    const o = slot.index * 4;
    // An unbounded member disables the test: a huge radius makes `dist < best` always true. So does
    // a slot whose members are all empty (no bound then, and nothing to skip).
    if (members.length === 0 || members.some((b) => !b)) {
      out.set([0, 0, 0, 1e10], o);
      continue;
    }
    if (slot.box) {
      const b = roundedBoxAround(members as Sphere[]);
      out.set(
        [
          b.center[0],
          b.center[1],
          b.center[2],
          pad(b.radius, Math.max(...b.half, b.radius)),
          b.half[0],
          b.half[1],
          b.half[2],
          Math.hypot(...b.half) + b.radius,
        ],
        o,
      );
    } else {
      const b = encloseAll(members)!;
      out.set([b.center[0], b.center[1], b.center[2], pad(b.radius)], o);
    }
  }
  return out;
}

/** Packs every uniform of a compiled scene for the document's current values at `time`. */
export function packUniforms(scene: IrScene, culling: CullingPlan, doc: SceneDocument, time: number): PackedUniforms {
  const env = envFrom(doc, time);
  const params = new Float32Array(Math.max(1, scene.paramVec4Count) * 4);
  for (const slot of scene.slots) {
    const v = resolveValue(slot, env);
    const o = slot.index * 4 + slot.component;
    if (typeof v === 'number') params[o] = v;
    else params.set(v, o);
  }
  // With a ground split (ground.ts) the sphere bounds the objects; the template meets the plane by ray intersection.
  const ground = findGround(scene.root);
  const root = shapeBound(ground ? ground.objects : scene.root, env);
  const sceneBound: PackedUniforms['sceneBound'] = root
    ? [root.center[0], root.center[1], root.center[2], root.radius]
    : null;
  const lipschitzMemo = new Map<IrShape, number>();
  const lipschitz = Math.min(MAX_LIPSCHITZ, shapeLipschitz(scene.root, env, lipschitzMemo));
  return {
    params,
    bounds: packBounds(culling, env),
    sceneBound,
    stepFactor: 1 / lipschitz,
    slowBound: slowBound(scene.root, env, lipschitzMemo),
  };
}

/** `slowBound` when no sphere can be given: it covers everything, so the scene-wide factor applies everywhere. */
const EVERYWHERE: [number, number, number, number] = [0, 0, 0, 1e10];
/** `slowBound` when every part is exact: every point is far outside it. */
const NOWHERE: [number, number, number, number] = [0, 0, 0, -1e10];

/**
 * The sphere around every child of the root union whose Lipschitz bound exceeds 1 (see
 * PackedUniforms.slowBound). The root union's field is the minimum of its children's, and the exact
 * children never overestimate their distance, so from a point whose distance d is no larger than its
 * distance to this sphere, a step of d reaches neither kind of surface. Anything else (a slow root
 * that is no union, an unbounded slow child) gives EVERYWHERE.
 */
function slowBound(root: IrShape, env: Env, lipschitzMemo: Map<IrShape, number>): [number, number, number, number] {
  let node = root;
  while (node.op === 'material') node = node.child;
  if (shapeLipschitz(node, env, lipschitzMemo) <= 1) return NOWHERE;
  if (node.op !== 'union') return EVERYWHERE;
  const memo = new Map<IrShape, Bound>();
  const slow: Bound[] = [];
  for (const child of node.children) {
    if (shapeLipschitz(child, env, lipschitzMemo) <= 1) continue;
    const b = shapeBound(child, env, memo);
    if (!b) return EVERYWHERE;
    if (b.radius >= 0) slow.push(b);
  }
  const b = encloseAll(slow);
  if (!b) return NOWHERE;
  return [b.center[0], b.center[1], b.center[2], b.radius * (1 + 1e-5) + 1e-5];
}
