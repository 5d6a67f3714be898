import type { GraphNode, SceneDocument, Vec3 } from '@sdfgraph/graph';
import { encodeParam } from '../ir/encode.js';
import type { IrValue } from '../ir/types.js';
import { getKind } from '../kinds/registry.js';

/** Current param values and time, used to resolve IR arguments on the CPU. */
export interface Env {
  nodes: ReadonlyMap<string, GraphNode>;
  time: number;
  /** Memo for value nodes within one resolution pass. */
  memo: Map<unknown, number | Vec3>;
}

/** Builds an environment from a document's current values. */
export function envFrom(doc: SceneDocument, time: number): Env {
  return { nodes: new Map(doc.nodes.map((n) => [n.id, n])), time, memo: new Map() };
}

/** Resolves one IR argument to its number (or triple) for the given environment. */
export function resolveValue(v: IrValue, env: Env): number | Vec3 {
  if (v.t === 'const') return v.value;
  if (v.t === 'slot') {
    const node = env.nodes.get(v.nodeId);
    const spec = node ? getKind(node.kind)?.params.find((p) => p.name === v.param) : undefined;
    if (!node || !spec) return v.type === 'vec3' ? [0, 0, 0] : 0;
    return encodeParam(spec, node.params[v.param]);
  }
  const hit = env.memo.get(v.node);
  if (hit !== undefined) return hit;
  const value = v.node.def.cpu(resolveArgs(v.node.args, env), { time: env.time });
  env.memo.set(v.node, value);
  return value;
}

/** Resolves a whole argument record. */
export function resolveArgs(args: Record<string, IrValue>, env: Env): Record<string, number | Vec3> {
  const out: Record<string, number | Vec3> = {};
  for (const [k, v] of Object.entries(args)) out[k] = resolveValue(v, env);
  return out;
}
