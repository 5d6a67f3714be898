import type { SceneDocument } from '@sdfgraph/graph';

/**
 * The lowest zoom at which node text can be read: node titles are 11 CSS px at zoom 1
 * (styles/canvas.css), and text below 11 px is hard to read (issue 19, item 7).
 */
export const READABLE_ZOOM = 1;

/** Padding around framed nodes, as a fraction of their extent (React Flow's fitView padding). */
export const FRAME_PADDING = 0.15;

export interface Box {
  x: number;
  y: number;
  width: number;
  height: number;
}

/**
 * The nodes a scene's first view frames. All of them when they fit the canvas at a readable zoom;
 * otherwise the Scene Output and the nodes nearest it upstream, ring by ring (its inputs, their
 * inputs, ...), as many whole rings as fit, so the view opens on readable text where the scene
 * ends instead of on an overview too small to read. Frame all (F) still shows everything.
 */
export function startViewNodes(
  doc: SceneDocument,
  boxes: ReadonlyMap<string, Box>,
  canvas: { width: number; height: number },
): string[] {
  const all = doc.nodes.map((n) => n.id).filter((id) => boxes.has(id));
  if (fits(all, boxes, canvas) || !boxes.has(doc.output)) return all;
  let kept = [doc.output];
  let ring = [doc.output];
  const seen = new Set(kept);
  while (ring.length > 0) {
    const inputs = new Set(ring);
    ring = [
      ...new Set(
        doc.edges
          .filter((e) => inputs.has(e.to.node) && !seen.has(e.from.node) && boxes.has(e.from.node))
          .map((e) => e.from.node),
      ),
    ];
    if (ring.length === 0 || !fits([...kept, ...ring], boxes, canvas)) break;
    for (const id of ring) seen.add(id);
    kept = [...kept, ...ring];
  }
  return kept;
}

/** True when the boxes of `ids`, padded as fitView pads them, fit the canvas at READABLE_ZOOM or closer. */
function fits(
  ids: readonly string[],
  boxes: ReadonlyMap<string, Box>,
  canvas: { width: number; height: number },
): boolean {
  const bs = ids.map((id) => boxes.get(id)!);
  const width = Math.max(...bs.map((b) => b.x + b.width)) - Math.min(...bs.map((b) => b.x));
  const height = Math.max(...bs.map((b) => b.y + b.height)) - Math.min(...bs.map((b) => b.y));
  // The zoom fitView picks for these bounds (xyflow's getViewportForBounds).
  const zoom = Math.min(canvas.width / (width * (1 + FRAME_PADDING)), canvas.height / (height * (1 + FRAME_PADDING)));
  return zoom >= READABLE_ZOOM;
}
