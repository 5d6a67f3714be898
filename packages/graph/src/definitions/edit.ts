import { checkParam } from '../checkParam.js';
import { LIMITS } from '../limits.js';
import type { OpResult } from '../ops.js';
import type { GraphEdge, GraphNode, ParamValue, PortType, SceneDocument } from '../types.js';
import { definitionParamSpec } from './catalog.js';
import { retarget } from './expand.js';
import { idAllocator, spliceInstances } from './splice.js';
import { definitionIdOf, definitionKind, RESERVED_DEFINITION_IDS, type Definition } from './types.js';

/**
 * Pure edits of a document's definitions, for the editor. Each returns a new document (the input is not
 * changed) or `{ ok: false, reason }` with a sentence to show.
 */

const DEFINITION_ID = /^[A-Za-z][A-Za-z0-9_]*$/;
const refuse = (reason: string): OpResult => ({ ok: false, reason });

/** Why `id` cannot name a new definition in `doc`, or null when it can. */
export function definitionIdProblem(doc: SceneDocument, id: string): string | null {
  if (!DEFINITION_ID.test(id))
    return `"${id.slice(0, 64)}" is not a valid definition id: it must start with a letter and hold only letters, digits and "_".`;
  if (id.length > LIMITS.definitionIdLength)
    return `The definition id "${id.slice(0, 64)}…" is longer than ${LIMITS.definitionIdLength} characters.`;
  if (RESERVED_DEFINITION_IDS.includes(id))
    return `"${id}" cannot name a definition: "${definitionKind(id)}" is a built-in kind of definition graphs.`;
  if ((doc.definitions ?? []).some((d) => d.id === id)) return `A definition with id "${id}" already exists.`;
  return null;
}

/** Adds a definition (a copy of `def`) at the end of the document's definitions. */
export function addDefinition(doc: SceneDocument, def: Definition): OpResult {
  const problem = definitionIdProblem(doc, def.id);
  if (problem) return refuse(problem);
  if ((doc.definitions ?? []).length >= LIMITS.definitions)
    return refuse(`A scene holds at most ${LIMITS.definitions} definitions.`);
  return { ok: true, doc: { ...doc, definitions: [...(doc.definitions ?? []), structuredClone(def)] } };
}

/** Every instance of definition `id`: in the scene (`definition` undefined) and in definition graphs. */
export function instancesOf(doc: SceneDocument, id: string): { node: string; definition?: string }[] {
  const kind = definitionKind(id);
  const found: { node: string; definition?: string }[] = doc.nodes
    .filter((n) => n.kind === kind)
    .map((n) => ({ node: n.id }));
  for (const def of doc.definitions ?? [])
    for (const n of def.graph?.nodes ?? []) if (n.kind === kind) found.push({ node: n.id, definition: def.id });
  return found;
}

/** Removes definition `id`; refused while any instance of it is left (inline or delete those first). */
export function removeDefinition(doc: SceneDocument, id: string): OpResult {
  if (!(doc.definitions ?? []).some((d) => d.id === id)) return refuse(`There is no definition "${id}".`);
  const users = instancesOf(doc, id);
  if (users.length > 0) {
    const named = users
      .slice(0, 3)
      .map(
        (u) => `node "${u.node}" ${u.definition !== undefined ? `in definition "${u.definition}"` : 'in the scene'}`,
      );
    const more = users.length > 3 ? ` and ${users.length - 3} more` : '';
    return refuse(`Definition "${id}" is still used by ${named.join(', ')}${more}; delete or inline them first.`);
  }
  const definitions = doc.definitions!.filter((d) => d.id !== id);
  const out: SceneDocument = { ...doc, definitions };
  if (definitions.length === 0) delete out.definitions;
  return { ok: true, doc: out };
}

/** Renames definition `from` to `to`, and every instance's kind with it (in the scene and in definitions). */
export function renameDefinition(doc: SceneDocument, from: string, to: string): OpResult {
  if (!(doc.definitions ?? []).some((d) => d.id === from)) return refuse(`There is no definition "${from}".`);
  if (from === to) return { ok: true, doc };
  const problem = definitionIdProblem(doc, to);
  if (problem) return refuse(problem);
  const oldKind = definitionKind(from);
  const rekind = (nodes: GraphNode[]) =>
    nodes.map((n) => (n.kind === oldKind ? { ...n, kind: definitionKind(to) } : n));
  const definitions = doc.definitions!.map((d) => {
    const renamed = d.id === from ? { ...d, id: to } : d;
    return renamed.graph ? { ...renamed, graph: { ...renamed.graph, nodes: rekind(renamed.graph.nodes) } } : renamed;
  });
  return { ok: true, doc: { ...doc, nodes: rekind(doc.nodes), definitions } };
}

/**
 * Replaces definition `id` by `edit(copy)` (the copy may be changed in place or a new object returned), then
 * brings every instance along: params the definition no longer declares go, new ones get their default, kept
 * values stay when still valid (a float out of its new range is clamped, any other invalid value reset to the
 * default); edges into ports that went or changed type go, and so do animation tracks on removed params.
 */
export function updateDefinition(
  doc: SceneDocument,
  id: string,
  edit: (def: Definition) => Definition | void,
): OpResult {
  const old = (doc.definitions ?? []).find((d) => d.id === id);
  if (!old) return refuse(`There is no definition "${id}".`);
  const copy = structuredClone(old);
  const next = edit(copy) ?? copy;
  if (next.id !== id) return refuse(`Use renameDefinition to change the id of definition "${id}".`);
  const kind = definitionKind(id);
  const portTypes = (d: Definition) =>
    new Map<string, PortType>([
      ...d.shapes.map((s) => [s, 'sdf'] as const),
      ...d.params.map((p) => [p.name, p.type] as const),
    ]);
  const before = portTypes(old);
  const after = portTypes(next);
  const syncNode = (n: GraphNode): GraphNode => (n.kind === kind ? { ...n, params: syncParams(next, n.params) } : n);
  const syncGraph = (nodes: GraphNode[], edges: GraphEdge[]) => {
    const instances = new Set(nodes.filter((n) => n.kind === kind).map((n) => n.id));
    const keep = (e: GraphEdge) =>
      !instances.has(e.to.node) || (after.has(e.to.port) && after.get(e.to.port) === before.get(e.to.port));
    return { nodes: nodes.map(syncNode), edges: edges.filter(keep) };
  };
  const definitions = doc.definitions!.map((d) => {
    const body = d.id === id ? next : d;
    return body.graph ? { ...body, graph: { ...body.graph, ...syncGraph(body.graph.nodes, body.graph.edges) } } : body;
  });
  const out: SceneDocument = { ...doc, ...syncGraph(doc.nodes, doc.edges), definitions };
  if (doc.animation) {
    const instances = new Set(doc.nodes.filter((n) => n.kind === kind).map((n) => n.id));
    const names = new Set(next.params.map((p) => p.name));
    const tracks = doc.animation.tracks.filter(
      (t) => !('node' in t.target) || !instances.has(t.target.node) || names.has(t.target.param),
    );
    out.animation = { ...doc.animation, tracks };
  }
  return { ok: true, doc: out };
}

/** An instance's params for definition `def`: kept where still valid, clamped or defaulted otherwise. */
function syncParams(def: Definition, old: Readonly<Record<string, ParamValue>>): Record<string, ParamValue> {
  const params: Record<string, ParamValue> = {};
  for (const p of def.params) {
    const spec = definitionParamSpec(p);
    const value = old[p.name];
    if (value !== undefined && checkParam(spec, value) === null) params[p.name] = value;
    else if (spec.type === 'float' && typeof value === 'number')
      params[p.name] = Math.min(spec.max, Math.max(spec.min, value));
    else params[p.name] = Array.isArray(p.default) ? [...p.default] : p.default;
  }
  return params;
}

/**
 * Turns one instance in the scene back into the nodes of its definition (one level: instances inside it stay
 * instances). Copies keep their ids where the scene has none such, else get `<instance>_<id>` (made unique).
 * Animation tracks on the instance's params move to the params its values were written into.
 */
export function inlineInstance(doc: SceneDocument, nodeId: string): OpResult {
  const node = doc.nodes.find((n) => n.id === nodeId);
  if (!node) return refuse(`There is no node "${nodeId}".`);
  const id = definitionIdOf(node.kind);
  if (id === null) return refuse(`Node "${nodeId}" is not an instance of a definition.`);
  const def = (doc.definitions ?? []).find((d) => d.id === id);
  if (!def)
    return refuse(`Node "${nodeId}" is an instance of definition "${id}", which this document does not define.`);
  if (!def.graph)
    return refuse(`Node "${nodeId}" is an instance of "${id}", a GLSL definition: its code has no nodes to inline.`);
  const used = new Set(doc.nodes.filter((n) => n.id !== nodeId).map((n) => n.id));
  const fresh = idAllocator(used);
  const graph = def.graph;
  const { graph: spliced, targets } = spliceInstances(
    doc,
    (n) => (n.id === nodeId ? { ...def, graph } : null),
    (_instance, inner) => fresh(used.has(inner) ? `${nodeId}_${inner}` : inner),
  );
  const out: SceneDocument = { ...doc, nodes: spliced.nodes, edges: spliced.edges };
  if (doc.animation) out.animation = retarget(doc.animation, targets);
  return { ok: true, doc: out };
}
