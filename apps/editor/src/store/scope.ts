import {
  definitionCatalog,
  documentCatalog,
  isGraphDefinition,
  type Catalog,
  type Definition,
  type GraphDefinition,
  type SceneDocument,
} from '@sdfgraph/graph';
import type { DocumentState } from './documentStore';

/**
 * The canvas edits one graph at a time: the scene's own, or the graph inside an open definition. A
 * scope path lists the open definitions, outermost first ([] = the scene). These pure functions give
 * the graph a path names as a document (so every graph operation and canvas function works on it
 * unchanged) and write an edited one back into the scene.
 */

/** The definition `id` of `doc`, if any. */
export function findDefinition(doc: Pick<SceneDocument, 'definitions'>, id: string): Definition | undefined {
  return doc.definitions?.find((d) => d.id === id);
}

/** The longest start of `path` whose entries are all graph definitions of `doc` (the rest went away, e.g. by undo). */
export function prunePath(doc: SceneDocument, path: readonly string[]): string[] {
  const out: string[] = [];
  for (const id of path) {
    const def = findDefinition(doc, id);
    if (!def || !isGraphDefinition(def) || out.includes(id)) break;
    out.push(id);
  }
  return out;
}

/** The definition open at the end of `path`, or null at the scene. */
export function openDefinitionOf(doc: SceneDocument, path: readonly string[]): GraphDefinition | null {
  if (path.length === 0) return null;
  const def = findDefinition(doc, path[path.length - 1]);
  return def && isGraphDefinition(def) ? def : null;
}

// One-entry caches: the store asks for the view and catalog of the same document many times per edit.
let lastView: { doc: SceneDocument; id: string; view: SceneDocument } | null = null;

/**
 * The graph `path` opens, as a document: the scene itself at the top, else the scene with the open
 * definition's nodes, edges and output in place of its own (name, camera, definitions stay).
 */
export function viewOf(doc: SceneDocument, path: readonly string[]): SceneDocument {
  const def = openDefinitionOf(doc, path);
  if (!def) return doc;
  if (lastView && lastView.doc === doc && lastView.id === def.id) return lastView.view;
  const view = { ...doc, nodes: def.graph.nodes, edges: def.graph.edges, output: def.graph.output };
  lastView = { doc, id: def.id, view };
  return view;
}

/** `doc` with the graph that `path` opens replaced by the nodes, edges and output of `view`. */
export function writeBack(doc: SceneDocument, path: readonly string[], view: SceneDocument): SceneDocument {
  const def = openDefinitionOf(doc, path);
  if (!def) return view;
  const g = def.graph;
  if (g.nodes === view.nodes && g.edges === view.edges && g.output === view.output) return doc;
  const graph = { nodes: view.nodes, edges: view.edges, output: view.output };
  return {
    ...doc,
    definitions: (doc.definitions ?? []).map((d) => (d.id === def.id ? { ...def, graph } : d)),
  };
}

let lastCatalog: { base: Catalog; defs: SceneDocument['definitions']; id: string; catalog: Catalog } | null = null;

/** The kinds the graph `path` opens may hold: built-ins and instances, and inside a definition its inner kinds. */
export function scopeCatalog(base: Catalog, doc: SceneDocument, path: readonly string[]): Catalog {
  const def = openDefinitionOf(doc, path);
  const id = def?.id ?? '';
  if (lastCatalog && lastCatalog.base === base && lastCatalog.defs === doc.definitions && lastCatalog.id === id)
    return lastCatalog.catalog;
  const catalog = def ? definitionCatalog(base, doc, def) : documentCatalog(base, doc);
  lastCatalog = { base, defs: doc.definitions, id, catalog };
  return catalog;
}

/** The titles of the scene and the open definitions, for the breadcrumbs ("Scene > Chain link"). */
export function scopeTitles(doc: SceneDocument, path: readonly string[]): string[] {
  return ['Scene', ...path.map((id) => findDefinition(doc, id)?.name ?? id)];
}

/**
 * The problems that belong to the graph `path` opens: a node id means a node of that graph only (a
 * definition may hold ids the scene also has), told apart by the diagnostic's path
 * (`definitions[2].graph.nodes[0]...` inside definition 2).
 */
export function problemsIn<T extends { path: string; nodeId?: string }>(
  problems: readonly T[],
  doc: SceneDocument,
  path: readonly string[],
): T[] {
  const def = openDefinitionOf(doc, path);
  const index = def ? (doc.definitions ?? []).indexOf(def) : -1;
  const prefix = `definitions[${index}].graph.`;
  return problems.filter((p) => !p.nodeId || (def ? p.path.startsWith(prefix) : !p.path.startsWith('definitions[')));
}

/**
 * Selects the node a problem names, first opening the definition its path is inside
 * (`definitions[2].graph.nodes[0]...`), or going back to the scene for a problem of the scene's graph.
 */
export function selectProblemNode(
  docs: { getState(): Pick<DocumentState, 'doc' | 'path' | 'openDefinition' | 'closeDefinition' | 'select'> },
  problemPath: string,
  nodeId: string,
): void {
  const m = /^definitions\[(\d+)\]\.graph\./.exec(problemPath);
  const def = m ? docs.getState().doc.definitions?.[Number(m[1])] : undefined;
  const target = def ? [def.id] : [];
  const { path } = docs.getState();
  if (path.join('/') !== target.join('/')) {
    docs.getState().closeDefinition(0);
    if (def) docs.getState().openDefinition(def.id);
  }
  docs.getState().select([nodeId]);
}
