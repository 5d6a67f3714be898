import { canConnect, inputPorts, type Catalog, type PortRef, type SceneDocument } from '@sdfgraph/graph';

/**
 * Why dropping a wire from `from` onto `to` would be refused, or null when it is allowed. A taken
 * single input does not count against it: `connect` replaces the old wire, as node editors do.
 */
export function connectionProblem(doc: SceneDocument, catalog: Catalog, from: PortRef, to: PortRef): string | null {
  const target = doc.nodes.find((n) => n.id === to.node);
  const sig = target ? catalog.get(target.kind) : undefined;
  const port = sig ? inputPorts(sig).find((p) => p.name === to.port) : undefined;
  const edges =
    port && !port.variadic ? doc.edges.filter((e) => !(e.to.node === to.node && e.to.port === to.port)) : doc.edges;
  return canConnect({ ...doc, edges }, catalog, from, to);
}
