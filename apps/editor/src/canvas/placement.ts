import type { SceneDocument } from '@sdfgraph/graph';
import { CATALOG } from '@sdfgraph/compiler';
import { DEFAULT_NODE_SIZE } from './autoLayout';

type Size = { width: number; height: number };
type Point = { x: number; y: number };

/** An axis-aligned rectangle in flow coordinates. */
export type Rect = Point & Size;

/** Where a new node goes, and whether it lies in the visible canvas (else the view should move to it). */
export interface Placement extends Point {
  inView: boolean;
}

const GAP = 16;
/** Rings of candidate cells searched around the anchor. */
const RINGS = 12;

/**
 * Where a clicked-in node goes: next to the selected node when there is one (right of it, then
 * below, above, left), else the free cell nearest the centre of `view`, the part of the canvas the
 * user can see and reach (panels and overlays already taken off). A cell is free when its rectangle
 * keeps a gap to every node; among free cells, those wholly inside `view` win. When none is, the
 * nearest free cell is returned with `inView: false`, so the caller can bring it into sight.
 */
export function placeNewNode(
  doc: SceneDocument,
  view: Rect,
  sizes: ReadonlyMap<string, Size> = new Map(),
  selection: readonly string[] = [],
  size: Size = DEFAULT_NODE_SIZE,
): Placement {
  const rects = doc.nodes.map((n) => ({ ...n.position, ...(sizes.get(n.id) ?? DEFAULT_NODE_SIZE) }));
  const free = (p: Point) =>
    rects.every(
      (r) =>
        p.x + size.width + GAP <= r.x ||
        r.x + r.width + GAP <= p.x ||
        p.y + size.height + GAP <= r.y ||
        r.y + r.height + GAP <= p.y,
    );
  const visible = (p: Point) =>
    p.x >= view.x &&
    p.y >= view.y &&
    p.x + size.width <= view.x + view.width &&
    p.y + size.height <= view.y + view.height;
  const anchors = anchorsOf(doc, view, sizes, selection, size);
  // Ring by ring, every anchor in order: a free cell just below the selection beats one five cells right of it.
  const cells = Array.from({ length: RINGS }, (_, ring) => anchors.flatMap((a) => ringCells(a, size, ring))).flat();
  // Each cell also slid into the view: a view a few nodes wide rarely lines up with the grid.
  const candidates = cells.flatMap((c) => [into(c, view, size), c]);
  const fits = candidates.filter(free);
  const seen = fits.find(visible);
  if (seen) return { ...seen, inView: true };
  const any = fits[0] ?? candidates[0];
  return { ...any, inView: visible(any) };
}

/** `p` moved the least to bring a node of `size` inside `view` (unchanged when it cannot fit). */
function into(p: Point, view: Rect, size: Size): Point {
  const clamp = (v: number, lo: number, hi: number) => (hi < lo ? v : Math.min(hi, Math.max(lo, v)));
  return {
    x: Math.round(clamp(p.x, Math.ceil(view.x), Math.floor(view.x + view.width - size.width))),
    y: Math.round(clamp(p.y, Math.ceil(view.y), Math.floor(view.y + view.height - size.height))),
  };
}

/** Preferred top-left corners, best first: beside the last selected node, or centred in the view. */
function anchorsOf(
  doc: SceneDocument,
  view: Rect,
  sizes: ReadonlyMap<string, Size>,
  selection: readonly string[],
  size: Size,
): Point[] {
  const centred = {
    x: Math.round(view.x + view.width / 2 - size.width / 2),
    y: Math.round(view.y + view.height / 2 - size.height / 2),
  };
  const picked = [...selection]
    .reverse()
    .map((id) => doc.nodes.find((n) => n.id === id))
    .find((n) => n !== undefined);
  if (!picked) return [centred];
  const s = sizes.get(picked.id) ?? DEFAULT_NODE_SIZE;
  const { x, y } = picked.position;
  return [
    { x: x + s.width + GAP * 3, y },
    { x, y: y + s.height + GAP * 2 },
    { x, y: y - size.height - GAP * 2 },
    { x: x - size.width - GAP * 3, y },
    centred,
  ];
}

/** The node-sized cells of ring `ring` around `anchor` (ring 0 is the anchor itself), nearest first. */
function ringCells(anchor: Point, size: Size, ring: number): Point[] {
  const stepX = size.width + GAP * 2;
  const stepY = size.height + GAP;
  const cells: (Point & { d: number })[] = [];
  for (let dy = -ring; dy <= ring; dy++) {
    for (let dx = -ring; dx <= ring; dx++) {
      if (Math.max(Math.abs(dx), Math.abs(dy)) !== ring) continue;
      cells.push({ x: anchor.x + dx * stepX, y: anchor.y + dy * stepY, d: Math.hypot(dx * stepX, dy * stepY) });
    }
  }
  // Nearest on screen first, so "the nearest free cell" means what it says.
  return cells.sort((a, b) => a.d - b.d).map(({ x, y }) => ({ x, y }));
}

/** Measured on the canvas (styles/canvas.css): head and padding, one row, and the width limits of a node. */
const NODE_HEAD = 36;
const NODE_ROW = 18;
const NODE_MIN_WIDTH = 168;
const NODE_MAX_WIDTH = 240;

/**
 * The size a node of `kind` will have once drawn (its title and id side by side, one row per input
 * and param), for placing it before it has been measured; a little generous, so that a guess never
 * makes nodes overlap.
 */
export function estimatedNodeSize(kind: string): Size {
  const sig = CATALOG.get(kind);
  if (!sig) return DEFAULT_NODE_SIZE;
  const idChars = kind.split('.')[1]?.length ?? 8;
  const width = Math.min(NODE_MAX_WIDTH, Math.max(NODE_MIN_WIDTH, 7 * sig.title.length + 6 * (idChars + 1) + 58));
  return { width, height: NODE_HEAD + NODE_ROW * (sig.inputs.length + sig.params.length) };
}
