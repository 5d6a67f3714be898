import { dropNodeTracks } from './animationOps.js';
import { LIMITS } from './limits.js';
import { defaultParams, inputPorts, nodeOutputType, OUTPUT_PORT, type Catalog } from './signature.js';
import { topoSort } from './topoSort.js';
import type {
  CameraSettings,
  GraphEdge,
  GraphNode,
  ParamValue,
  PortRef,
  RenderSettings,
  SceneDocument,
} from './types.js';
import { checkParam } from './validate.js';

/**
 * Pure graph operations used by the editor. Each returns a new document and never mutates its input.
 * Operations that can be refused return `{ ok: false, reason }` with a sentence to show the user.
 */
export type OpResult = { ok: true; doc: SceneDocument } | { ok: false; reason: string };

/** Picks a fresh node id such as `sphere3`, unique within the document. */
export function freshId(doc: SceneDocument, kind: string): string {
  const base = (kind.split('.').pop() ?? 'node').replace(/[^A-Za-z0-9]/g, '').slice(0, 40) || 'node';
  const used = new Set(doc.nodes.map((n) => n.id));
  for (let i = 1; ; i++) if (!used.has(`${base}${i}`)) return `${base}${i}`;
}

/** Adds a node of `kind` with default params at `position`. */
export function addNode(
  doc: SceneDocument,
  catalog: Catalog,
  kind: string,
  position: { x: number; y: number },
  id = freshId(doc, kind),
): OpResult {
  const sig = catalog.get(kind);
  if (!sig) return { ok: false, reason: `Unknown node kind "${kind}".` };
  if (doc.nodes.some((n) => n.id === id)) return { ok: false, reason: `A node with id "${id}" already exists.` };
  const node: GraphNode = { id, kind, params: defaultParams(sig), position: { ...position } };
  return { ok: true, doc: { ...doc, nodes: [...doc.nodes, node] } };
}

/** Removes nodes, every edge touching them and their animation tracks. The output node cannot be removed. */
export function removeNodes(doc: SceneDocument, ids: readonly string[]): OpResult {
  const gone = new Set(ids.filter((id) => id !== doc.output));
  return {
    ok: true,
    doc: {
      ...doc,
      nodes: doc.nodes.filter((n) => !gone.has(n.id)),
      edges: doc.edges.filter((e) => !gone.has(e.from.node) && !gone.has(e.to.node)),
      ...(doc.animation ? { animation: dropNodeTracks(doc.animation, gone) } : {}),
    },
  };
}

/** Checks whether an edge from `from` to `to` would be valid, and why not. */
export function canConnect(doc: SceneDocument, catalog: Catalog, from: PortRef, to: PortRef): string | null {
  const a = doc.nodes.find((n) => n.id === from.node);
  const b = doc.nodes.find((n) => n.id === to.node);
  if (!a || !b) return 'Both ends of a connection must be existing nodes.';
  if (a.id === b.id) return 'A node cannot be connected to itself.';
  const sa = catalog.get(a.kind);
  const sb = catalog.get(b.kind);
  if (!sa || !sb) return 'Unknown node kind.';
  // A definition's Param node outputs the type of the param it names.
  const output = nodeOutputType(sa, a.params);
  if (from.port !== OUTPUT_PORT || output === null) return `${sa.title} has no output "${from.port}".`;
  const port = inputPorts(sb).find((p) => p.name === to.port);
  if (!port) return `${sb.title} has no input "${to.port}".`;
  if (port.type !== output)
    return `${sa.title} outputs ${output}, but input "${port.name}" of ${sb.title} takes ${port.type}.`;
  if (reaches(doc, b.id, a.id)) return 'That connection would make a cycle.';
  if (
    !port.variadic &&
    doc.edges.some((e) => e.to.node === to.node && e.to.port === to.port && e.from.node !== from.node)
  ) {
    return `Input "${port.name}" already has a connection; disconnect it first.`;
  }
  if (doc.edges.some((e) => sameEdge(e, { from, to }))) return 'These ports are already connected.';
  return null;
}

/**
 * Connects two ports after a type check. A non-variadic input that already has an edge is replaced,
 * as dragging a new wire onto a taken input does in every node editor.
 */
export function connect(doc: SceneDocument, catalog: Catalog, from: PortRef, to: PortRef): OpResult {
  const target = doc.nodes.find((n) => n.id === to.node);
  const port =
    target && catalog.get(target.kind)
      ? inputPorts(catalog.get(target.kind)!).find((p) => p.name === to.port)
      : undefined;
  const kept =
    port && !port.variadic ? doc.edges.filter((e) => !(e.to.node === to.node && e.to.port === to.port)) : doc.edges;
  const reason = canConnect({ ...doc, edges: kept }, catalog, from, to);
  if (reason) return { ok: false, reason };
  return { ok: true, doc: { ...doc, edges: [...kept, { from: { ...from }, to: { ...to } }] } };
}

/** Removes one edge (matched by its ends). */
export function disconnect(doc: SceneDocument, edge: GraphEdge): OpResult {
  return { ok: true, doc: { ...doc, edges: doc.edges.filter((e) => !sameEdge(e, edge)) } };
}

/** Sets one param after checking it against the kind's spec. */
export function setParam(
  doc: SceneDocument,
  catalog: Catalog,
  nodeId: string,
  name: string,
  value: ParamValue,
): OpResult {
  const node = doc.nodes.find((n) => n.id === nodeId);
  if (!node) return { ok: false, reason: `No node "${nodeId}".` };
  const spec = catalog.get(node.kind)?.params.find((p) => p.name === name);
  if (!spec) return { ok: false, reason: `Node "${nodeId}" has no param "${name}".` };
  const problem = checkParam(spec, value);
  if (problem) return { ok: false, reason: `${name} ${problem}.` };
  return {
    ok: true,
    doc: {
      ...doc,
      nodes: doc.nodes.map((n) => (n.id === nodeId ? { ...n, params: { ...n.params, [name]: value } } : n)),
    },
  };
}

/** Moves nodes (editor positions only). */
export function moveNodes(doc: SceneDocument, positions: ReadonlyMap<string, { x: number; y: number }>): SceneDocument {
  return {
    ...doc,
    nodes: doc.nodes.map((n) => (positions.has(n.id) ? { ...n, position: { ...positions.get(n.id)! } } : n)),
  };
}

/**
 * Sets a node's display label, cut to the format's `LIMITS.labelLength` so the document stays one a
 * file may hold; an empty label removes it (the node then shows its id).
 */
export function setLabel(doc: SceneDocument, nodeId: string, label: string): OpResult {
  if (!doc.nodes.some((n) => n.id === nodeId)) return { ok: false, reason: `No node "${nodeId}".` };
  const kept = label.slice(0, LIMITS.labelLength);
  const nodes = doc.nodes.map((n) => {
    if (n.id !== nodeId) return n;
    const { label: _old, ...rest } = n;
    return kept ? { ...rest, label: kept } : rest;
  });
  return { ok: true, doc: { ...doc, nodes } };
}

/** Sets the scene's name, cut to `LIMITS.nameLength`; an empty name removes it. */
export function setName(doc: SceneDocument, name: string): SceneDocument {
  const { name: _old, ...rest } = doc;
  const kept = name.slice(0, LIMITS.nameLength);
  return kept ? { ...rest, name: kept } : rest;
}

/** Sets the view the scene opens with; `undefined` removes it (the renderer's default view). */
export function setCamera(doc: SceneDocument, camera: CameraSettings | undefined): SceneDocument {
  const { camera: _old, ...rest } = doc;
  return camera ? { ...rest, camera } : rest;
}

/** Sets one saved render option; the key and value are checked by `checkEdit`, as a file's are. */
export function setRenderOption(doc: SceneDocument, key: string, value: RenderSettings[string]): SceneDocument {
  return { ...doc, render: { ...doc.render, [key]: value } };
}

/** Drops the scene's saved render options (back to the renderer's defaults). */
export function clearRenderOptions(doc: SceneDocument): SceneDocument {
  const { render: _old, ...rest } = doc;
  return rest;
}

/** Node ids in dependency order (inputs before the nodes that use them). */
export function topologicalOrder(doc: SceneDocument): string[] {
  return topoSort(
    doc.nodes.map((n) => n.id),
    doc.edges,
  ).order;
}

function sameEdge(a: GraphEdge, b: GraphEdge): boolean {
  return (
    a.from.node === b.from.node && a.from.port === b.from.port && a.to.node === b.to.node && a.to.port === b.to.port
  );
}

/** True when `to` can be reached from `from` by following edges forward. */
function reaches(doc: SceneDocument, from: string, to: string): boolean {
  const seen = new Set<string>();
  const stack = [from];
  while (stack.length) {
    const id = stack.pop()!;
    if (id === to) return true;
    if (seen.has(id)) continue;
    seen.add(id);
    for (const e of doc.edges) if (e.from.node === id) stack.push(e.to.node);
  }
  return false;
}
