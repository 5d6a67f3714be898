import { describe, expect, it } from 'vitest';
import { CATALOG } from '@sdfgraph/compiler';
import { addNode, connect, type SceneDocument } from '@sdfgraph/graph';
import { DEFAULT_PRESET_ID, getPreset } from '@sdfgraph/presets';
import { toFlowEdges, toFlowNodes } from './flowModel';

const NO_SIZES = new Map<string, { width: number; height: number }>();

function edited(doc: SceneDocument, r: ReturnType<typeof addNode>): SceneDocument {
  if (!r.ok) throw new Error(r.reason);
  return r.doc;
}

describe('flow model', () => {
  it('hands over unchanged nodes and edges as the same objects, so only edited ones redraw', () => {
    const doc = getPreset(DEFAULT_PRESET_ID)!.document;
    const nodes = toFlowNodes(doc, CATALOG, [], [], NO_SIZES);
    const edges = toFlowEdges(doc, CATALOG, []);

    const added = edited(doc, addNode(doc, CATALOG, 'sdf.box', { x: 0, y: 0 }, 'box9'));
    const nodes2 = toFlowNodes(added, CATALOG, [], [], NO_SIZES, nodes);
    expect(nodes2).toHaveLength(nodes.length + 1);
    expect(nodes2.slice(0, -1).every((n, i) => n === nodes[i])).toBe(true);

    // Wiring the box into the scene's union changes the union's driver labels: it alone is new.
    const wired = edited(
      added,
      connect(added, CATALOG, { node: 'box9', port: 'out' }, { node: 'unionN1', port: 'shapes' }),
    );
    const nodes3 = toFlowNodes(wired, CATALOG, [], [], NO_SIZES, nodes2);
    expect(nodes3.filter((n, i) => n !== nodes2[i]).map((n) => n.id)).toEqual(['unionN1']);
    const edges3 = toFlowEdges(wired, CATALOG, [], edges);
    expect(edges3.slice(0, edges.length).every((e, i) => e === edges[i])).toBe(true);

    // Selecting a node and an edge redraws just those.
    const nodes4 = toFlowNodes(wired, CATALOG, ['box9'], [], NO_SIZES, nodes3);
    expect(nodes4.filter((n, i) => n !== nodes3[i]).map((n) => [n.id, n.selected])).toEqual([['box9', true]]);
    const edges4 = toFlowEdges(wired, CATALOG, [edges3[0].id], edges3);
    expect(edges4.filter((e, i) => e !== edges3[i]).map((e) => [e.id, e.selected])).toEqual([[edges3[0].id, true]]);
    // A problem on a node is drawn on it.
    const nodes5 = toFlowNodes(
      wired,
      CATALOG,
      ['box9'],
      [{ severity: 'error', code: 'x', path: '', message: 'bad', nodeId: 'box9' }],
      NO_SIZES,
      nodes4,
    );
    expect(nodes5.filter((n, i) => n !== nodes4[i]).map((n) => n.data.problems)).toEqual([['bad']]);
  });
});
