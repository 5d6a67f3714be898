import {
  definitionKind,
  PARAM_KIND,
  SHAPE_KIND,
  updateDefinition,
  type Definition,
  type DefinitionParam,
  type GraphEdge,
  type GraphNode,
  type OpResult,
  type SceneDocument,
} from '@sdfgraph/graph';

/**
 * Pure edits of a definition's head (name, params, shapes) as the definition inspector makes them: on top
 * of the graph package's `updateDefinition` (which brings instances along), a rename keeps values, wires
 * and the definition's own Param / Shape Input nodes under the new name.
 */

type Graph = { nodes: GraphNode[]; edges: GraphEdge[] };

/** Applies `fn` to the scene's graph and to every graph definition's graph. */
function mapGraphs(doc: SceneDocument, fn: (g: Graph, inside: string | null) => Graph): SceneDocument {
  const top = fn(doc, null);
  const definitions = doc.definitions?.map((d) =>
    d.graph ? { ...d, graph: { ...d.graph, ...fn(d.graph, d.id) } } : d,
  );
  return { ...doc, nodes: top.nodes, edges: top.edges, ...(definitions ? { definitions } : {}) };
}

/** `doc` with definition `id` replaced by `fn(definition)`; `doc` itself when there is none. */
function withDefinition(doc: SceneDocument, id: string, fn: (d: Definition) => Definition): SceneDocument {
  if (!doc.definitions?.some((d) => d.id === id)) return doc;
  return { ...doc, definitions: doc.definitions.map((d) => (d.id === id ? fn(d) : d)) };
}

/** Sets the title a definition shows in the palette and on its instances. */
export function setDefinitionName(doc: SceneDocument, id: string, name: string): SceneDocument {
  return withDefinition(doc, id, (d) => ({ ...d, name: name.slice(0, 200) }));
}

/**
 * Renames ports of definition `id` everywhere they are named: keys of its instances' params, wires into
 * its instances, the definition's own `def.param` / `def.shape` nodes (`inner`), animation tracks on
 * instance params; inner nodes naming a port in `removed` go, with their wires.
 */
function renamePorts(
  doc: SceneDocument,
  id: string,
  inner: string,
  renamed: Readonly<Record<string, string>>,
  removed: ReadonlySet<string>,
): SceneDocument {
  const to = (n: string) => renamed[n] ?? n;
  const kind = definitionKind(id);
  const out = mapGraphs(doc, (g, inside) => {
    const instances = new Set(g.nodes.filter((n) => n.kind === kind).map((n) => n.id));
    const gone = new Set<string>();
    const nodes = g.nodes.flatMap((n) => {
      if (n.kind === kind)
        return [{ ...n, params: Object.fromEntries(Object.entries(n.params).map(([k, v]) => [to(k), v])) }];
      if (inside !== id || n.kind !== inner) return [n];
      if (removed.has(String(n.params.name))) return (gone.add(n.id), []);
      return [{ ...n, params: { ...n.params, name: to(String(n.params.name)) } }];
    });
    const edges = g.edges
      .filter((e) => !gone.has(e.from.node) && !gone.has(e.to.node))
      .map((e) => (instances.has(e.to.node) ? { ...e, to: { ...e.to, port: to(e.to.port) } } : e));
    return { nodes, edges };
  });
  if (!out.animation) return out;
  const instances = new Set(doc.nodes.filter((n) => n.kind === kind).map((n) => n.id));
  const tracks = out.animation.tracks.map((t) =>
    'node' in t.target && instances.has(t.target.node)
      ? { ...t, target: { ...t.target, param: to(t.target.param) } }
      : t,
  );
  return { ...out, animation: { ...out.animation, tracks } };
}

/**
 * Replaces definition `id`'s params by `params`; `renamed` maps old names to new ones. The definition's
 * Param nodes follow a rename (those reading a removed param go, with their wires), and every instance
 * is brought along by `updateDefinition` (values kept where still valid, clamped or defaulted otherwise).
 */
export function setDefinitionParams(
  doc: SceneDocument,
  id: string,
  params: DefinitionParam[],
  renamed: Readonly<Record<string, string>> = {},
): OpResult {
  const old = doc.definitions?.find((d) => d.id === id);
  if (!old) return { ok: false, reason: `There is no definition "${id}".` };
  const kept = new Set(params.map((p) => p.name));
  const removed = new Set(old.params.map((p) => p.name).filter((n) => !kept.has(renamed[n] ?? n)));
  // The old head with the new names, so that updateDefinition sees renamed values as kept ones.
  const head = old.params.map((p) => ({ ...p, name: renamed[p.name] ?? p.name }));
  const moved = withDefinition(renamePorts(doc, id, PARAM_KIND, renamed, removed), id, (d) => ({ ...d, params: head }));
  return updateDefinition(moved, id, (d) => ({ ...d, params }));
}

/** Replaces definition `id`'s shape inputs (see `setDefinitionParams` for how instances and nodes follow). */
export function setDefinitionShapes(
  doc: SceneDocument,
  id: string,
  shapes: string[],
  renamed: Readonly<Record<string, string>> = {},
): OpResult {
  const old = doc.definitions?.find((d) => d.id === id);
  if (!old) return { ok: false, reason: `There is no definition "${id}".` };
  const removed = new Set(old.shapes.filter((n) => !shapes.includes(renamed[n] ?? n)));
  const head = old.shapes.map((n) => renamed[n] ?? n);
  const moved = withDefinition(renamePorts(doc, id, SHAPE_KIND, renamed, removed), id, (d) => ({ ...d, shapes: head }));
  return updateDefinition(moved, id, (d) => ({ ...d, shapes }));
}

/** Where definition `id` is used: instance node ids in the scene, and the definitions whose graphs hold one. */
export function definitionUses(doc: SceneDocument, id: string): { scene: string[]; definitions: string[] } {
  const kind = definitionKind(id);
  return {
    scene: doc.nodes.filter((n) => n.kind === kind).map((n) => n.id),
    definitions: (doc.definitions ?? []).filter((d) => d.graph?.nodes.some((n) => n.kind === kind)).map((d) => d.id),
  };
}

/** A param name not yet used by `params` ("param", "param2", ...), following the param-name rule. */
export function freshParamName(taken: readonly string[], base = 'param'): string {
  for (let i = 1; ; i++) {
    const name = i === 1 ? base : `${base}${i}`;
    if (!taken.includes(name)) return name;
  }
}
