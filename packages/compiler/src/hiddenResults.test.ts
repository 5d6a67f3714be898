import { describe, expect, it } from 'vitest';
import { defaultParams, type GraphEdge, type GraphNode, type ParamValue, type SceneDocument } from '@sdfgraph/graph';
import { getKind } from './kinds/registry.js';
import { findHiddenResults } from './hiddenResults.js';

/** A node with the catalog's defaults (what a click in the palette makes), overridden by `params`. */
const node = (id: string, kind: string, params: Record<string, ParamValue> = {}): GraphNode => ({
  id,
  kind,
  params: { ...defaultParams(getKind(kind)!), ...params },
  position: { x: 0, y: 0 },
});
const edge = (from: string, to: string, port: string): GraphEdge => ({
  from: { node: from, port: 'out' },
  to: { node: to, port },
});

/** `op` of a sphere (a) and a box (b), each with its default params unless given. */
function pair(
  op: string,
  sphere: Record<string, ParamValue> = {},
  box: Record<string, ParamValue> = {},
  order: 'sphere-box' | 'box-sphere' = 'sphere-box',
): SceneDocument {
  const [a, b] = order === 'sphere-box' ? ['s', 'b'] : ['b', 's'];
  return {
    format: 'sdfgraph',
    version: 1,
    name: 'pair',
    nodes: [node('s', 'sdf.sphere', sphere), node('b', 'sdf.box', box), node('op', op), node('out', 'scene.output')],
    edges: [edge(a, 'op', 'a'), edge(b, 'op', 'b'), edge('op', 'out', 'shape')],
    output: 'out',
  };
}

const kinds = (doc: SceneDocument) => findHiddenResults(doc).map((f) => f.kind);

describe('findHiddenResults', () => {
  it('finds nothing hidden in the first combinations of a default sphere and a default box', () => {
    for (const op of ['op.union', 'op.smoothUnion', 'op.intersection', 'op.subtraction', 'op.smoothSubtraction']) {
      expect(kinds(pair(op)), op).toEqual([]);
      expect(kinds(pair(op, {}, {}, 'box-sphere')), `${op} box first`).toEqual([]);
    }
  });

  it('says a box inside a sphere adds nothing to their union (the old defaults: radius 1, half size 0.5)', () => {
    const found = findHiddenResults(pair('op.union', { radius: 1 }));
    expect(found).toEqual([
      {
        kind: 'inside',
        node: 'op',
        message: '"Union": "Box" lies entirely inside "Sphere", so it adds nothing to the union.',
      },
    ]);
  });

  it('says box minus a sphere that covers it removes everything, and that nothing is drawn', () => {
    expect(kinds(pair('op.subtraction', { radius: 1 }, {}, 'box-sphere'))).toEqual(['empty', 'removesAll']);
  });

  it('says sphere minus a box inside it only hollows it out', () => {
    const found = findHiddenResults(pair('op.subtraction', { radius: 1 }));
    expect(found.map((f) => f.message)).toEqual([
      '"Subtraction": "Box" lies entirely inside "Sphere", so the cut is a hidden hollow and the outside looks unchanged.',
    ]);
  });

  it('says an intersection of shapes that do not meet is empty', () => {
    const doc = pair('op.intersection', {}, {});
    doc.nodes.push(node('t', 'domain.translate', { offset: [3, 0, 0] }));
    doc.edges = doc.edges
      .filter((e) => !(e.from.node === 'b' && e.to.node === 'op'))
      .concat(edge('b', 't', 'shape'), edge('t', 'op', 'b'));
    expect(kinds(doc)).toEqual(['empty', 'disjoint']);
  });

  it('reports nothing it cannot prove: surfaces that touch, and an unbounded plane', () => {
    expect(kinds(pair('op.union', { radius: 0.5 }, { size: [0.5, 0.5, 0.5] }))).toEqual([]);
    const doc = pair('op.union');
    doc.nodes[1] = node('b', 'sdf.plane');
    expect(kinds(doc)).toEqual([]);
  });

  it('leaves a scene with nothing connected to the output alone', () => {
    const doc = pair('op.union');
    doc.edges = doc.edges.filter((e) => e.to.node !== 'out');
    expect(findHiddenResults(doc)).toEqual([]);
  });
});
