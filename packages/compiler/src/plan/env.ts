import type { GraphNode, SceneDocument, Vec3 } from '@sdfgraph/graph';
import { encodeParam } from '../ir/encode.js';
import { kindParams } from '../ir/lower.js';
import type { IrCall, IrValue } from '../ir/types.js';

/** The instance whose definition body an environment evaluates: its resolved params and the caller's environment. */
export interface Frame {
  call: IrCall;
  /** The instance's param values, by the definition's param index. */
  args: (number | Vec3)[];
  /** Where the instance sits: its shape inputs are evaluated there. */
  parent: Env;
  /** The outermost instance in the scene graph: what picking reports for a hit inside its body. */
  pick: string;
}

/** Current param values and time, used to resolve IR arguments on the CPU. */
export interface Env {
  doc: SceneDocument;
  nodes: ReadonlyMap<string, GraphNode>;
  /** The nodes of each definition's graph, by definition id then node id. */
  defNodes: ReadonlyMap<string, ReadonlyMap<string, GraphNode>>;
  time: number;
  /** Memo for value nodes within one resolution pass. */
  memo: Map<unknown, number | Vec3>;
  /** Inside a definition's body: the instance being evaluated (absent at the scene's level). */
  frame?: Frame;
  /** The environments of the instances evaluated from this one, made once each. */
  frames?: Map<IrCall, Env>;
}

/** Builds an environment from a document's current values. */
export function envFrom(doc: SceneDocument, time: number): Env {
  const defNodes = new Map(
    (doc.definitions ?? []).map((d) => [d.id, new Map((d.graph?.nodes ?? []).map((n) => [n.id, n]))]),
  );
  return { doc, nodes: new Map(doc.nodes.map((n) => [n.id, n])), defNodes, time, memo: new Map() };
}

/**
 * The environment of an instance's definition body, evaluated from `env`: its params resolved once
 * (they do not depend on the point), a memo of its own (the same value node has another value in another
 * instance), and shape inputs evaluated back in `env`.
 */
export function enterCall(call: IrCall, env: Env): Env {
  if (!env.frames) env.frames = new Map();
  let inner = env.frames.get(call);
  if (!inner) {
    const args = call.def.params.map((p) => resolveValue(call.args[p.name], env));
    const pick = env.frame ? env.frame.pick : call.id;
    inner = { ...env, memo: new Map(), frames: new Map(), frame: { call, args, parent: env, pick } };
    env.frames.set(call, inner);
  }
  return inner;
}

/** An instance's params by the definition's param names (what custom shapes and kinds read). */
export function namedArgs(env: Env): Record<string, number | Vec3> {
  const out: Record<string, number | Vec3> = {};
  const frame = env.frame!;
  frame.call.def.params.forEach((p, i) => (out[p.name] = frame.args[i]));
  return out;
}

/** Resolves one IR argument to its number (or triple) for the given environment. */
export function resolveValue(v: IrValue, env: Env): number | Vec3 {
  if (v.t === 'const') return v.value;
  if (v.t === 'param') {
    const value = env.frame?.args[v.index];
    return value ?? (v.type === 'vec3' ? [0, 0, 0] : 0);
  }
  if (v.t === 'slot') {
    const node = v.definition ? env.defNodes.get(v.definition)?.get(v.nodeId) : env.nodes.get(v.nodeId);
    const spec = node ? kindParams(env.doc, node.kind).find((p) => p.name === v.param) : undefined;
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
