import type { Edge, Node } from '@xyflow/react';
import {
  inputPorts,
  type Catalog,
  type Diagnostic,
  type GraphNode,
  type KindSignature,
  type SceneDocument,
} from '@sdfgraph/graph';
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

/**
 * Builds the canvas nodes from the document and selection (the store is the source of truth). A
 * node that draws the same as in `previous` (same document node, selection, size, wiring labels and
 * problems) is that same object, so that after an edit React Flow and the memoized node component
 * redraw only the nodes it touched (a whole-graph redraw took 100-300 ms in SwiftShader's page).
 */
export function toFlowNodes(
  doc: SceneDocument,
  catalog: Catalog,
  selection: readonly string[],
  problems: readonly Diagnostic[],
  measured: ReadonlyMap<string, { width: number; height: number }>,
  previous: readonly SdfFlowNode[] = [],
): SdfFlowNode[] {
  const before = new Map(previous.map((f) => [f.id, f]));
  const selected = new Set(selection);
  const byNode = new Map<string, string[]>();
  for (const p of problems)
    if (p.nodeId && p.severity === 'error') byNode.set(p.nodeId, [...(byNode.get(p.nodeId) ?? []), p.message]);
  const labels = new Map(doc.nodes.map((n) => [n.id, n.label || n.id]));
  const drivers = new Map<string, Record<string, string>>();
  for (const e of doc.edges) {
    const d = drivers.get(e.to.node) ?? {};
    d[e.to.port] = d[e.to.port]
      ? `${d[e.to.port]}, ${labels.get(e.from.node)}`
      : (labels.get(e.from.node) ?? e.from.node);
    drivers.set(e.to.node, d);
  }
  const out: SdfFlowNode[] = [];
  for (const n of doc.nodes) {
    const sig = catalog.get(n.kind);
    if (!sig) continue;
    const m = measured.get(n.id);
    const next: SdfFlowNode = {
      id: n.id,
      type: 'sdf',
      position: n.position,
      selected: selected.has(n.id),
      deletable: n.id !== doc.output,
      ...(m ? { measured: m } : {}),
      data: {
        node: n,
        sig,
        drivers: drivers.get(n.id) ?? {},
        problems: byNode.get(n.id) ?? [],
        isOutput: n.id === doc.output,
      },
    };
    const old = before.get(n.id);
    out.push(old && drawsSame(old, next) ? old : next);
  }
  return out;
}

function drawsSame(a: SdfFlowNode, b: SdfFlowNode): boolean {
  return (
    a.data.node === b.data.node &&
    a.selected === b.selected &&
    a.deletable === b.deletable &&
    a.data.isOutput === b.data.isOutput &&
    a.measured?.width === b.measured?.width &&
    a.measured?.height === b.measured?.height &&
    sameEntries(a.data.drivers, b.data.drivers) &&
    sameEntries(a.data.problems, b.data.problems)
  );
}

function sameEntries(a: Record<string, string> | string[], b: Record<string, string> | string[]): boolean {
  const ka = Object.keys(a);
  if (ka.length !== Object.keys(b).length) return false;
  return ka.every((k) => (a as Record<string, string>)[k] === (b as Record<string, string>)[k]);
}

/** Builds the canvas edges, coloured by the type they carry; an unchanged edge is its object in `previous` (see toFlowNodes). */
export function toFlowEdges(
  doc: SceneDocument,
  catalog: Catalog,
  selectedEdges: readonly string[],
  previous: readonly Edge[] = [],
): Edge[] {
  const selected = new Set(selectedEdges);
  const kinds = new Map(doc.nodes.map((n) => [n.id, catalog.get(n.kind)]));
  const before = new Map(previous.map((f) => [f.id, f]));
  return doc.edges.map((e) => {
    const id = edgeKey(e);
    const sig = kinds.get(e.to.node);
    const type = sig ? (inputPorts(sig).find((p) => p.name === e.to.port)?.type ?? 'sdf') : 'sdf';
    const old = before.get(id);
    // The key names both ends, so only the selection and the port's type change how an edge draws.
    if (old && old.selected === selected.has(id) && old.style?.stroke === PORT_COLORS[type]) return old;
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
