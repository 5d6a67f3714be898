import { Graph, layout } from '@dagrejs/dagre';
import type { SceneDocument } from '@sdfgraph/graph';

/** Estimated node size when the canvas has not measured a node yet. */
export const DEFAULT_NODE_SIZE = { width: 180, height: 90 };

/**
 * Lays the graph out left to right (inputs left of the nodes that use them) with dagre.
 * `sizes` are measured node sizes; returns new top-left positions for every node.
 */
export function autoLayout(
  doc: SceneDocument,
  sizes: ReadonlyMap<string, { width: number; height: number }> = new Map(),
): Map<string, { x: number; y: number }> {
  const g = new Graph();
  g.setGraph({ rankdir: 'LR', nodesep: 28, ranksep: 70, marginx: 0, marginy: 0 });
  g.setDefaultEdgeLabel(() => ({}));
  for (const n of doc.nodes) {
    const s = sizes.get(n.id) ?? DEFAULT_NODE_SIZE;
    g.setNode(n.id, { width: s.width, height: s.height });
  }
  for (const e of doc.edges) g.setEdge(e.from.node, e.to.node);
  layout(g);
  const out = new Map<string, { x: number; y: number }>();
  for (const n of doc.nodes) {
    const laid = g.node(n.id) as { x: number; y: number; width: number; height: number };
    out.set(n.id, { x: Math.round(laid.x - laid.width / 2), y: Math.round(laid.y - laid.height / 2) });
  }
  return out;
}
