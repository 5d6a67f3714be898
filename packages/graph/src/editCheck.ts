import type { Catalog } from './signature.js';
import type { Diagnostic, SceneDocument } from './types.js';
import { validateGraph } from './validate.js';

/**
 * Checks an edited document the way `parseDocument` checks a file, but only where an edit can have
 * changed it: the document's own fields (name, camera, render block, output) and the nodes listed in
 * `touched`. The diagnostics are the ones a file with the same content would get, with the same
 * messages and the nodes' real paths, so an editor that runs every edit through this check never
 * holds a document that it could not open again. Edges are left out (the graph operations check
 * connections), so the cost grows with `touched`, not with the document.
 *
 * @example
 * const problems = checkEdit({ ...doc, render: { maxDistance: 5e6 } }, catalog);
 * // [{ path: 'render.maxDistance', message: 'render.maxDistance must be between -1000000 and 1000000.', ... }]
 */
export function checkEdit(doc: SceneDocument, catalog: Catalog, touched: readonly string[] = []): Diagnostic[] {
  // Nodes that tracks animate stay in, so the animation's checks see its targets.
  const animated = (doc.animation?.tracks ?? []).flatMap((t) => ('node' in t.target ? [t.target.node] : []));
  const wanted = new Set([doc.output, ...touched, ...animated]);
  const index: number[] = [];
  const nodes = doc.nodes.filter((n, i) => wanted.has(n.id) && index.push(i) > 0);
  const r = validateGraph({ ...doc, nodes, edges: [] }, catalog);
  if (r.ok) return [];
  // The check saw a shortened node list: give node paths the positions they have in the document.
  return r.errors.map((d) => {
    const m = /^nodes\[(\d+)\]/.exec(d.path);
    if (!m) return d;
    const real = `nodes[${index[Number(m[1])]}]`;
    return { ...d, path: real + d.path.slice(m[0].length), message: d.message.split(m[0]).join(real) };
  });
}
