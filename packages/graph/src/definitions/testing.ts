import type { GraphEdge, GraphNode, ParamValue, SceneDocument } from '../types.js';
import type { Definition, GraphDefinition } from './types.js';

/** Small builders for the definition tests (graph package only; the catalog is `testCatalog()`). */

/** A node at the origin. */
export const node = (id: string, kind: string, params: Record<string, ParamValue> = {}): GraphNode => ({
  id,
  kind,
  params,
  position: { x: 0, y: 0 },
});

/** An edge from `from`'s output to input `port` of `to`. */
export const edge = (from: string, to: string, port: string): GraphEdge => ({
  from: { node: from, port: 'out' },
  to: { node: to, port },
});

/**
 * Definition "blob": a sphere whose radius is the param `radius` (0.1..2, default 0.5), united with the
 * shape input `a`.
 */
export function blobDefinition(): GraphDefinition {
  return {
    id: 'blob',
    name: 'Blob',
    params: [{ name: 'radius', type: 'float', default: 0.5, min: 0.1, max: 2 }],
    shapes: ['a'],
    graph: {
      nodes: [
        node('r', 'def.param', { name: 'radius' }),
        node('s', 'sdf.sphere', { radius: 1 }),
        node('a', 'def.shape', { name: 'a' }),
        node('u', 'op.union'),
        node('o', 'def.output'),
      ],
      edges: [edge('r', 's', 'radius'), edge('s', 'u', 'a'), edge('a', 'u', 'b'), edge('u', 'o', 'shape')],
      output: 'o',
    },
  };
}

/** A definition whose graph is a single instance of each of `uses` (or a sphere), unioned. */
export function usingDefinition(id: string, uses: readonly string[]): GraphDefinition {
  const inner =
    uses.length > 0 ? uses.map((u, i) => node(`i${i}`, `def.${u}`)) : [node('s', 'sdf.sphere', { radius: 1 })];
  return {
    id,
    name: id,
    params: [],
    shapes: [],
    graph: {
      nodes: [...inner, node('n', 'op.unionN'), node('o', 'def.output')],
      edges: [...inner.map((n) => edge(n.id, 'n', 'shapes')), edge('n', 'o', 'shape')],
      output: 'o',
    },
  };
}

/**
 * A scene using "blob": a box feeds the instance's shape input, a Number node drives its radius, and the
 * instance feeds the output.
 */
export function blobScene(definitions: Definition[] = [blobDefinition()]): SceneDocument {
  return {
    format: 'sdfgraph',
    version: 2,
    nodes: [
      node('box', 'sdf.box', { size: [1, 1, 1] }),
      node('num', 'value.number', { value: 0.7 }),
      node('b1', 'def.blob', { radius: 0.5 }),
      node('out', 'scene.output'),
    ],
    edges: [edge('box', 'b1', 'a'), edge('num', 'b1', 'radius'), edge('b1', 'out', 'shape')],
    output: 'out',
    definitions,
  };
}
