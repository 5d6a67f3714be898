import {
  DEFINITION_OUTPUT_KIND,
  LIMITS,
  OUTPUT_KIND,
  validateGraph,
  type Catalog,
  type Definition,
  type GraphEdge,
  type GraphNode,
  type SceneDocument,
} from '@sdfgraph/graph';

/** Part of a graph as it travels through the clipboard or the snippet library. */
export interface Fragment {
  format: 'sdfgraph-fragment';
  version: 1;
  nodes: GraphNode[];
  /** Only edges whose two ends are both in `nodes`. */
  edges: GraphEdge[];
  /** The definitions the nodes' instances use (so a paste into another scene brings them); checked on insertion. */
  definitions?: Definition[];
}

/** A graph has exactly one output node (the scene's, or a definition's): copies never carry it. */
const isOutputKind = (kind: string) => kind === OUTPUT_KIND || kind === DEFINITION_OUTPUT_KIND;

/** Copies the given nodes (never the Scene Output) and the edges between them. */
export function extractFragment(doc: SceneDocument, ids: readonly string[]): Fragment {
  const wanted = new Set(ids);
  const nodes = doc.nodes.filter((n) => wanted.has(n.id) && !isOutputKind(n.kind));
  const kept = new Set(nodes.map((n) => n.id));
  const edges = doc.edges.filter((e) => kept.has(e.from.node) && kept.has(e.to.node));
  return structuredClone({ format: 'sdfgraph-fragment', version: 1, nodes, edges });
}

/**
 * Reads clipboard text as a fragment. Accepts a fragment or a whole scene document (its nodes minus
 * the output). Returns null for anything else; the nodes themselves are validated on insertion.
 */
export function parseFragment(text: string): Fragment | null {
  if (text.length > LIMITS.fileBytes) return null;
  let raw: unknown;
  try {
    raw = JSON.parse(text);
  } catch {
    return null;
  }
  if (!raw || typeof raw !== 'object') return null;
  const obj = raw as Record<string, unknown>;
  if (obj.format !== 'sdfgraph-fragment' && obj.format !== 'sdfgraph') return null;
  if (!Array.isArray(obj.nodes) || !Array.isArray(obj.edges)) return null;
  const nodes = (obj.nodes as GraphNode[]).filter((n) => n && typeof n === 'object' && !isOutputKind(n.kind));
  const ids = new Set(nodes.map((n) => n?.id));
  const edges = (obj.edges as GraphEdge[]).filter(
    (e) => e && typeof e === 'object' && ids.has(e.from?.node) && ids.has(e.to?.node),
  );
  const definitions = Array.isArray(obj.definitions) ? { definitions: obj.definitions as Definition[] } : {};
  return { format: 'sdfgraph-fragment', version: 1, nodes, edges, ...definitions };
}

/**
 * Hands out node ids the way `freshId` does (the kind's last segment plus the lowest free number),
 * for many nodes at once: one set of used ids and one counter per base name, so a paste of n nodes
 * takes time linear in n instead of a scan of the whole document per node.
 */
function idAllocator(doc: SceneDocument): (kind: string) => string {
  const used = new Set(doc.nodes.map((n) => n.id));
  const next = new Map<string, number>();
  return (kind) => {
    const base = (kind.split('.').pop() ?? 'node').replace(/[^A-Za-z0-9]/g, '').slice(0, 40) || 'node';
    let i = next.get(base) ?? 1;
    while (used.has(`${base}${i}`)) i++;
    next.set(base, i + 1);
    used.add(`${base}${i}`);
    return `${base}${i}`;
  };
}

const count = (n: number) => n.toLocaleString('en');

/**
 * Adds a fragment's nodes with fresh ids (offset on the canvas) and its internal edges, then validates
 * the whole result, so a hostile clipboard can never put an invalid node into the document. The
 * node and edge limits are checked before any work, so an oversized paste is refused at once.
 * Returns the new document and the old-to-new id map, or a sentence saying why it was refused.
 */
export function insertFragment(
  doc: SceneDocument,
  catalog: Catalog,
  fragment: Fragment,
  offset: { x: number; y: number },
): { doc: SceneDocument; ids: Map<string, string> } | string {
  if (fragment.nodes.length === 0) return 'There is nothing to paste.';
  const nodeCount = doc.nodes.length + fragment.nodes.length;
  if (nodeCount > LIMITS.nodes) {
    return (
      `The paste was refused: it holds ${count(fragment.nodes.length)} nodes, and with the scene's ` +
      `${count(doc.nodes.length)} that makes ${count(nodeCount)}; a scene holds at most ${count(LIMITS.nodes)}.`
    );
  }
  const edgeCount = doc.edges.length + fragment.edges.length;
  if (edgeCount > LIMITS.edges) {
    return (
      `The paste was refused: it holds ${count(fragment.edges.length)} connections, and with the scene's ` +
      `${count(doc.edges.length)} that makes ${count(edgeCount)}; a scene holds at most ${count(LIMITS.edges)}.`
    );
  }
  const ids = new Map<string, string>();
  const allocate = idAllocator(doc);
  const added: GraphNode[] = [];
  for (const n of fragment.nodes) {
    if (typeof n.kind !== 'string' || typeof n.id !== 'string') return 'The pasted data is not a valid graph.';
    const id = allocate(n.kind);
    ids.set(n.id, id);
    const pos = n.position && typeof n.position === 'object' ? n.position : { x: 0, y: 0 };
    added.push({ ...structuredClone(n), id, position: { x: Number(pos.x) + offset.x, y: Number(pos.y) + offset.y } });
  }
  const edges = fragment.edges.map((e) => ({
    from: { node: ids.get(e.from.node)!, port: e.from.port },
    to: { node: ids.get(e.to.node)!, port: e.to.port },
  }));
  const candidate: SceneDocument = { ...doc, nodes: [...doc.nodes, ...added], edges: [...doc.edges, ...edges] };
  const checked = validateGraph(candidate, catalog);
  if (!checked.ok) return `The pasted nodes are not valid: ${checked.errors[0].message}`;
  return { doc: candidate, ids };
}
