import { describe, expect, it } from 'vitest';
import type { SceneDocument } from '@sdfgraph/graph';
import { startViewNodes, type Box } from './startView';

/** A chain a -> b -> c -> d -> out, nodes 200 x 100 placed 250 apart. */
const chain = (): { doc: SceneDocument; boxes: Map<string, Box> } => {
  const ids = ['a', 'b', 'c', 'd', 'out'];
  const doc: SceneDocument = {
    format: 'sdfgraph',
    version: 1,
    output: 'out',
    nodes: ids.map((id, i) => ({ id, kind: 'k', params: {}, position: { x: i * 250, y: 0 } })),
    edges: ids.slice(1).map((to, i) => ({ from: { node: ids[i], port: 'out' }, to: { node: to, port: 'in' } })),
  };
  return { doc, boxes: new Map(ids.map((id, i) => [id, { x: i * 250, y: 0, width: 200, height: 100 }])) };
};

describe('start view', () => {
  it('frames every node when they all fit at a readable zoom', () => {
    const { doc, boxes } = chain();
    // 1200 x 100 padded by 15%: 1380 x 115 needs a canvas at least that large at zoom 1.
    expect(startViewNodes(doc, boxes, { width: 1380, height: 400 })).toEqual(['a', 'b', 'c', 'd', 'out']);
  });

  it('otherwise frames the output and as many rings of its inputs as fit', () => {
    const { doc, boxes } = chain();
    // d + out span 450 (518 padded); c + d + out span 700 (805 padded).
    expect(startViewNodes(doc, boxes, { width: 700, height: 400 })).toEqual(['out', 'd']);
    expect(startViewNodes(doc, boxes, { width: 810, height: 400 })).toEqual(['out', 'd', 'c']);
    expect(startViewNodes(doc, boxes, { width: 300, height: 400 })).toEqual(['out']);
  });
});
