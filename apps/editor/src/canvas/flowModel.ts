import type { Edge, Node } from '@xyflow/react';
import { inputPorts, type Catalog, type Diagnostic, type GraphNode, type KindSignature, type SceneDocument } from '@sdfgraph/graph';
import { edgeKey } from '../store/edgeKey';
import { PORT_COLORS } from '../shared/portStyle';

/** What a canvas node draws: the document node, its kind, its wiring and its problems. */
export interface SdfNodeData extends Record<string, unknown> {
  node: GraphNode;
  sig: KindSignature;
  /** Input port name -> label of the node driving it. */
  drivers: Record<string, string>;
  /** Problems that name this node (compile and shader errors). */
  problems: string[];
  isOutput: boolean;
}

export type SdfFlowNode = Node<SdfNodeData, 'sdf'>;

/** Builds the canvas nodes from the document and selection (the store is the source of truth). */
export function toFlowNodes(
  doc: SceneDocument,
  catalog: Catalog,
  selection: readonly string[],
  problems: readonly Diagnostic[],
  measured: ReadonlyMap<string, { width: number; height: number }>,
): SdfFlowNode[] {
  const selected = new Set(selection);
  const byNode = new Map<string, string[]>();
  for (const p of problems) if (p.nodeId && p.severity === 'error') byNode.set(p.nodeId, [...(byNode.get(p.nodeId) ?? []), p.message]);
  const labels = new Map(doc.nodes.map((n) => [n.id, n.label || n.id]));
  const drivers = new Map<string, Record<string, string>>();
  for (const e of doc.edges) {
    const d = drivers.get(e.to.node) ?? {};
    d[e.to.port] = d[e.to.port] ? `${d[e.to.port]}, ${labels.get(e.from.node)}` : (labels.get(e.from.node) ?? e.from.node);
    drivers.set(e.to.node, d);
  }
  const out: SdfFlowNode[] = [];
  for (const n of doc.nodes) {
    const sig = catalog.get(n.kind);
    if (!sig) continue;
    const m = measured.get(n.id);
    out.push({
      id: n.id,
      type: 'sdf',
      position: n.position,
      selected: selected.has(n.id),
      deletable: n.id !== doc.output,
      ...(m ? { measured: m } : {}),
      data: { node: n, sig, drivers: drivers.get(n.id) ?? {}, problems: byNode.get(n.id) ?? [], isOutput: n.id === doc.output },
    });
  }
  return out;
}

/** Builds the canvas edges, coloured by the type they carry. */
export function toFlowEdges(doc: SceneDocument, catalog: Catalog, selectedEdges: readonly string[]): Edge[] {
  const selected = new Set(selectedEdges);
  const kinds = new Map(doc.nodes.map((n) => [n.id, catalog.get(n.kind)]));
  return doc.edges.map((e) => {
    const id = edgeKey(e);
    const sig = kinds.get(e.to.node);
    const type = sig ? (inputPorts(sig).find((p) => p.name === e.to.port)?.type ?? 'sdf') : 'sdf';
    return {
      id,
      source: e.from.node,
      sourceHandle: e.from.port,
      target: e.to.node,
      targetHandle: e.to.port,
      selected: selected.has(id),
      style: { stroke: PORT_COLORS[type], strokeWidth: selected.has(id) ? 2.5 : 1.6 },
      data: { edge: e },
    };
  });
}
