import type { Animation, AnimationTrack } from '../animation.js';
import type { OpResult } from '../ops.js';
import type { Catalog } from '../signature.js';
import type { SceneDocument } from '../types.js';
import { definitionOrder } from './order.js';
import { idAllocator, spliceInstances, type HostGraph, type ParamTargets } from './splice.js';
import { definitionIdOf, type GraphDefinition } from './types.js';

/**
 * The expanded twin of a (valid) document: every instance replaced by a copy of its definition's nodes,
 * nested instances included, so no instance and no `definitions` block is left. Copied nodes get ids
 * `<instance>_<inner id>` (nested: `<outer>_<inner>_<node>`), with `_2`, `_3`, ... where that id is taken,
 * in document order, so the same document always expands to the same ids. A `def.param` becomes the
 * instance's value written into the param it fed, or the edge driving the instance's port; a `def.shape`
 * becomes the edge feeding the instance. Animation tracks on an instance's params move to the params its
 * value was written into (and are dropped where an edge drives the param instead).
 *
 * The compiler's tests compare a scene with its twin (same distances, same pixels), so this states what
 * an instance means. `_catalog` is accepted for symmetry with the other document functions; expansion needs
 * only the definitions.
 *
 * @throws Error naming the definition when an instance of a GLSL definition would have to be expanded
 *   (code has no nodes to copy), or when the definitions use each other in a cycle (validation refuses both).
 * @example
 * const twin = expandInstances(doc, CATALOG); // twin.nodes has no `def.*` kinds
 */
export function expandInstances(doc: SceneDocument, _catalog?: Catalog): SceneDocument {
  const ordered = definitionOrder(doc);
  if (!ordered.ok) throw new Error(`Cannot expand the scene's instances: ${ordered.message}`);
  const byId = new Map((doc.definitions ?? []).map((d) => [d.id, d]));
  const flat = new Map<string, GraphDefinition>();
  const pick = (kind: string, where: string): GraphDefinition | null => {
    const id = definitionIdOf(kind);
    if (id === null) return null;
    const def = byId.get(id);
    if (!def)
      throw new Error(`Cannot expand ${where}: it holds an instance of definition "${id}", which is not defined.`);
    if (!def.graph)
      throw new Error(
        `Cannot expand ${where}: it holds an instance of "${id}", a GLSL definition, whose code has no nodes to copy.`,
      );
    return flat.get(id)!;
  };
  // Dependencies first: each definition's graph is flattened with the flat graphs of those it uses.
  for (const id of ordered.order) {
    const def = byId.get(id)!;
    if (!def.graph) continue;
    const { graph } = expandGraph(def.graph, (kind) => pick(kind, `definition "${id}"`));
    flat.set(id, { ...def, graph: { ...def.graph, ...graph } });
  }
  const { graph, targets } = expandGraph(doc, (kind) => pick(kind, 'the scene'));
  const out: SceneDocument = { ...doc, nodes: graph.nodes, edges: graph.edges };
  delete out.definitions;
  if (doc.animation) out.animation = retarget(doc.animation, targets);
  return out;
}

/** Splices every instance of `graph`, naming copies `<instance>_<inner id>` made unique in the graph. */
function expandGraph(
  graph: HostGraph,
  pick: (kind: string) => GraphDefinition | null,
): { graph: HostGraph; targets: Map<string, ParamTargets> } {
  const used = new Set(graph.nodes.filter((n) => definitionIdOf(n.kind) === null).map((n) => n.id));
  const fresh = idAllocator(used);
  return spliceInstances(
    graph,
    (node) => pick(node.kind),
    (instanceId, innerId) => fresh(`${instanceId}_${innerId}`),
  );
}

/**
 * Animation after instances were replaced: a track on an instance's param becomes one track per param the
 * value was written into; a track on a param that an edge drives (so nothing was written) goes.
 */
export function retarget(animation: Animation, targets: ReadonlyMap<string, ParamTargets>): Animation {
  const tracks: AnimationTrack[] = [];
  for (const track of animation.tracks) {
    const t = track.target;
    if (!('node' in t) || !targets.has(t.node)) {
      tracks.push(track);
      continue;
    }
    for (const to of targets.get(t.node)!.get(t.param) ?? []) tracks.push({ ...track, target: { ...to } });
  }
  return { ...animation, tracks };
}

/** `expandInstances` for a caller that shows refusals: `{ ok: false, reason }` instead of an exception. */
export function tryExpandInstances(doc: SceneDocument, catalog?: Catalog): OpResult {
  try {
    return { ok: true, doc: expandInstances(doc, catalog) };
  } catch (e) {
    return { ok: false, reason: (e as Error).message };
  }
}
