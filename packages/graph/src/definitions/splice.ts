import { LIMITS } from '../limits.js';
import type { GraphEdge, GraphNode, ParamValue, Vec3 } from '../types.js';
import { DEFINITION_OUTPUT_KIND, PARAM_KIND, SHAPE_KIND, type GraphDefinition } from './types.js';

/**
 * Replacing one instance node by a copy of its definition's nodes, the step shared by `expandInstances`
 * (every instance, ids prefixed) and `inlineInstance` (one instance, ids kept where free).
 */

/** A graph that holds instances: the scene's nodes and edges, or a definition's. */
export interface HostGraph {
  nodes: GraphNode[];
  edges: GraphEdge[];
}

/** Where each param of one instance went: the copied nodes' params its value was written into. */
export type ParamTargets = Map<string, { node: string; param: string }[]>;

/** What a node inside the definition stands for once copied out: a node, a param value, or nothing. */
type Source = { node: string } | { value: ParamValue } | null;

const copyValue = (v: ParamValue): ParamValue => (Array.isArray(v) ? ([...v] as Vec3) : v);
const SPECIAL = new Set([PARAM_KIND, SHAPE_KIND, DEFINITION_OUTPUT_KIND]);

/**
 * Replaces the instances that `pick` returns a definition for (returns a new graph; the input is not changed):
 * - every node of the definition's graph but its `def.param`, `def.shape` and `def.output` nodes is copied,
 *   renamed by `allocate` (called once per copy, in document order), placed where the instance was (its output at the instance);
 * - an edge from `def.param` becomes an edge from whatever drives the instance's port of that param, or, when
 *   nothing does, the instance's value is written into the param the edge fed (`targets` says where);
 * - an edge from `def.shape` becomes an edge from whatever feeds that shape port (dropped when nothing does);
 * - the instance's outgoing edges start at what fed `def.output` instead, each where it was in the edge list,
 *   so the order of edges into variadic ports is kept; the copied edges follow the scene's.
 * Instances feeding instances are resolved through each other (the graph is acyclic).
 */
export function spliceInstances(
  host: HostGraph,
  pick: (node: GraphNode) => GraphDefinition | null,
  allocate: (instanceId: string, innerId: string) => string,
): { graph: HostGraph; targets: Map<string, ParamTargets> } {
  // Allocators hand out a fresh id per call: ask once per copied node.
  const ids = new Map<string, string>();
  const idFor = (instanceId: string, innerId: string): string => {
    const key = `${instanceId}\u0000${innerId}`;
    if (!ids.has(key)) ids.set(key, allocate(instanceId, innerId));
    return ids.get(key)!;
  };
  const instances = new Map<string, { node: GraphNode; def: GraphDefinition; inner: Map<string, GraphNode> }>();
  for (const node of host.nodes) {
    const def = pick(node);
    if (def) instances.set(node.id, { node, def, inner: new Map(def.graph.nodes.map((n) => [n.id, n])) });
  }
  const drivers = new Map<string, Map<string, string>>();
  for (const e of host.edges) {
    if (!instances.has(e.to.node)) continue;
    if (!drivers.has(e.to.node)) drivers.set(e.to.node, new Map());
    drivers.get(e.to.node)!.set(e.to.port, e.from.node);
  }
  const results = new Map<string, string | null>();
  /** The node a host node's output comes from once instances are gone (null: an instance with no result). */
  const resolve = (id: string): string | null => {
    const inst = instances.get(id);
    if (!inst) return id;
    if (!results.has(id)) {
      const into = inst.def.graph.edges.find((e) => e.to.node === inst.def.graph.output);
      const from = into ? sourceOf(id, into.from.node) : null;
      results.set(id, from !== null && 'node' in from ? from.node : null);
    }
    return results.get(id)!;
  };
  const sourceOf = (instanceId: string, innerId: string): Source => {
    const { node, def, inner } = instances.get(instanceId)!;
    const n = inner.get(innerId)!;
    if (n.kind !== PARAM_KIND && n.kind !== SHAPE_KIND) return { node: idFor(instanceId, innerId) };
    const name = String(n.params.name);
    const driver = drivers.get(instanceId)?.get(name);
    if (driver !== undefined) {
      const resolved = resolve(driver);
      return resolved !== null ? { node: resolved } : null;
    }
    if (n.kind === SHAPE_KIND) return null;
    return { value: copyValue(node.params[name] ?? def.params.find((p) => p.name === name)!.default) };
  };

  const targets = new Map<string, ParamTargets>();
  const copiesOf = new Map<string, GraphNode[]>();
  const innerEdges: GraphEdge[] = [];
  for (const [instanceId, { node, def, inner }] of instances) {
    const origin = inner.get(def.graph.output)?.position ?? { x: 0, y: 0 };
    const copies = new Map<string, GraphNode>();
    for (const n of def.graph.nodes) {
      if (SPECIAL.has(n.kind)) continue;
      const params = Object.fromEntries(Object.entries(n.params).map(([k, v]) => [k, copyValue(v)]));
      const position = offset(node.position, n.position, origin);
      copies.set(n.id, { ...n, id: idFor(instanceId, n.id), params, position });
    }
    const written: ParamTargets = new Map();
    for (const e of def.graph.edges) {
      const to = copies.get(e.to.node);
      const from = to ? sourceOf(instanceId, e.from.node) : null;
      if (!to || from === null) continue;
      if ('node' in from)
        innerEdges.push({ from: { node: from.node, port: e.from.port }, to: { node: to.id, port: e.to.port } });
      else {
        to.params[e.to.port] = from.value;
        const name = String(inner.get(e.from.node)!.params.name);
        written.set(name, [...(written.get(name) ?? []), { node: to.id, param: e.to.port }]);
      }
    }
    targets.set(instanceId, written);
    copiesOf.set(instanceId, [...copies.values()]);
  }
  const edges: GraphEdge[] = [];
  for (const e of host.edges) {
    if (instances.has(e.to.node)) continue;
    const from = resolve(e.from.node);
    if (from !== null) edges.push(from === e.from.node ? e : { from: { node: from, port: 'out' }, to: e.to });
  }
  const nodes = host.nodes.flatMap((n) => copiesOf.get(n.id) ?? [n]);
  return { graph: { nodes, edges: [...edges, ...innerEdges] }, targets };
}

type Point = { x: number; y: number };

/** Inner positions belong to the definition's own canvas: copies sit where the instance was, its output at it. */
function offset(base: Point, p: Point, origin: Point): Point {
  const clamp = (v: number) => Math.max(-LIMITS.maxAbsNumber, Math.min(LIMITS.maxAbsNumber, v));
  return { x: clamp(base.x + p.x - origin.x), y: clamp(base.y + p.y - origin.y) };
}

/**
 * Makes ids unique within `used` (which it extends): `base` itself when free and short enough, else
 * `base_2`, `base_3`, ... cut to the id length limit. Deterministic for the same calls in the same order.
 */
export function idAllocator(used: Set<string>): (base: string) => string {
  return (base) => {
    const cut = (s: string, room: number) => s.slice(0, Math.max(1, LIMITS.idLength - room));
    let id = cut(base, 0);
    for (let k = 2; used.has(id); k++) id = `${cut(base, String(k).length + 1)}_${k}`;
    used.add(id);
    return id;
  };
}
