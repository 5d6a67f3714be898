import { describe, expect, it } from 'vitest';
import type { SceneDocument } from '@sdfgraph/graph';
import { emptyScene } from '../defaultScene';
import { estimatedNodeSize, placeNewNode, type Rect } from './placement';

const SIZE = { width: 180, height: 90 };
const overlaps = (a: Rect, b: Rect) =>
  !(a.x + a.width <= b.x || b.x + b.width <= a.x || a.y + a.height <= b.y || b.y + b.height <= a.y);
const inside = (a: Rect, v: Rect) =>
  a.x >= v.x && a.y >= v.y && a.x + a.width <= v.x + v.width && a.y + a.height <= v.y + v.height;

/** Adds `count` nodes one after another as palette clicks do (each new node becomes the selection when `follow`). */
function clickIn(
  view: Rect,
  count: number,
  follow: boolean,
): { doc: SceneDocument; placed: Rect[]; inView: boolean[] } {
  let doc = emptyScene();
  doc = {
    ...doc,
    nodes: [{ ...doc.nodes[0], position: { x: view.x + view.width / 2 - 90, y: view.y + view.height / 2 - 45 } }],
  };
  const placed: Rect[] = [{ ...doc.nodes[0].position, ...SIZE }];
  const inView: boolean[] = [];
  let selection: string[] = follow ? [doc.nodes[0].id] : [];
  for (let i = 0; i < count; i++) {
    const at = placeNewNode(doc, view, new Map(), selection, SIZE);
    inView.push(at.inView);
    placed.push({ x: at.x, y: at.y, ...SIZE });
    doc = {
      ...doc,
      nodes: [...doc.nodes, { id: `n${i}`, kind: 'sdf.sphere', params: {}, position: { x: at.x, y: at.y } }],
    };
    if (follow) selection = [`n${i}`];
  }
  return { doc, placed, inView };
}

describe('placeNewNode', () => {
  const view = { x: -450, y: -300, width: 900, height: 600 };

  it('puts six clicked-in nodes inside the visible canvas, none over another (nothing selected)', () => {
    const { placed, inView } = clickIn(view, 6, false);
    expect(inView).toEqual([true, true, true, true, true, true]);
    for (const [i, r] of placed.entries()) {
      expect(inside(r, view), `node ${i}`).toBe(true);
      for (const o of placed.slice(0, i)) expect(overlaps(r, o)).toBe(false);
    }
  });

  it('puts each new node beside the selected one while there is room in sight', () => {
    const { placed, inView } = clickIn(view, 6, true);
    expect(inView.every(Boolean)).toBe(true);
    // The first goes right of the output node (the selection then), three gaps away.
    expect(placed[1]).toEqual({ x: placed[0].x + 180 + 48, y: placed[0].y, ...SIZE });
    for (const [i, r] of placed.entries()) {
      expect(inside(r, view), `node ${i}`).toBe(true);
      for (const o of placed.slice(0, i)) expect(overlaps(r, o)).toBe(false);
    }
  });

  it('keeps the old behaviour near the centre: the first free cell is the centre itself', () => {
    const doc = { ...emptyScene(), nodes: [{ ...emptyScene().nodes[0], position: { x: 2000, y: 2000 } }] };
    expect(placeNewNode(doc, view, new Map(), [], SIZE)).toEqual({ x: -90, y: -45, inView: true });
  });

  it('says so when no free spot is in sight, so the view can pan to it', () => {
    const small = { x: 0, y: 0, width: 200, height: 100 };
    const doc = { ...emptyScene(), nodes: [{ ...emptyScene().nodes[0], position: { x: 10, y: 5 } }] };
    const at = placeNewNode(doc, small, new Map(), [], SIZE);
    expect(at.inView).toBe(false);
    expect(overlaps({ ...at, ...SIZE }, { x: 10, y: 5, ...SIZE })).toBe(false);
  });

  it('estimates a taller box for kinds with more rows', () => {
    expect(estimatedNodeSize('mat.material').height).toBeGreaterThan(estimatedNodeSize('sdf.sphere').height);
  });
});
