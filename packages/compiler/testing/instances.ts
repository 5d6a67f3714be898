import { CATALOG } from '@sdfgraph/compiler';
import {
  defaultParams,
  type GraphDefinition,
  type GraphEdge,
  type GraphNode,
  type ParamValue,
  type SceneDocument,
  type Vec3,
} from '@sdfgraph/graph';

/**
 * Scenes with definitions for the compiler's instance tests (and the browser test that renders them):
 * a chain of link instances, a definition with a shape input, and a definition that holds instances of
 * another, so that monomorphized and nested functions are all exercised.
 */

/** A node with its kind's default params (built-in kinds) overridden by `params`. */
const node = (id: string, kind: string, params: Record<string, ParamValue> = {}): GraphNode => {
  const sig = CATALOG.get(kind);
  return { id, kind, params: { ...(sig ? defaultParams(sig) : {}), ...params }, position: { x: 0, y: 0 } };
};
const edge = (from: string, to: string, port: string): GraphEdge => ({
  from: { node: from, port: 'out' },
  to: { node: to, port },
});

/**
 * "chainLink": a link of half length `length`, turned by `angle` degrees about x, moved to `offset` and
 * coloured `tint`.
 */
export function chainLinkDefinition(): GraphDefinition {
  return {
    id: 'chainLink',
    name: 'Chain link',
    params: [
      { name: 'length', type: 'float', default: 0.3, min: 0, max: 2 },
      { name: 'angle', type: 'float', default: 0, min: -360, max: 360 },
      { name: 'offset', type: 'vec3', default: [0, 0, 0] },
      { name: 'tint', type: 'color', default: [1, 0.2, 0.1] },
    ],
    shapes: [],
    graph: {
      nodes: [
        node('len', 'def.param', { name: 'length' }),
        node('ang', 'def.param', { name: 'angle' }),
        node('off', 'def.param', { name: 'offset' }),
        node('tint', 'def.param', { name: 'tint' }),
        node('link', 'sdf.link', { halfLength: 0.3, majorRadius: 0.22, minorRadius: 0.06 }),
        node('rot', 'domain.rotate', { axis: [1, 0, 0], angle: 0 }),
        node('mat', 'mat.material', { color: [1, 1, 1] }),
        node('move', 'domain.translate', { offset: [0, 0, 0] }),
        node('o', 'def.output'),
      ],
      edges: [
        edge('len', 'link', 'halfLength'),
        edge('link', 'rot', 'shape'),
        edge('ang', 'rot', 'angle'),
        edge('rot', 'mat', 'shape'),
        edge('tint', 'mat', 'color'),
        edge('mat', 'move', 'shape'),
        edge('off', 'move', 'offset'),
        edge('move', 'o', 'shape'),
      ],
      output: 'o',
    },
  };
}

/** "capped": shape input `a` smoothly united with a sphere of radius `r` at `at`. */
export function cappedDefinition(): GraphDefinition {
  return {
    id: 'capped',
    name: 'Capped',
    params: [
      { name: 'r', type: 'float', default: 0.3, min: 0, max: 2 },
      { name: 'at', type: 'vec3', default: [0, 0.5, 0] },
    ],
    shapes: ['a'],
    graph: {
      nodes: [
        node('r', 'def.param', { name: 'r' }),
        node('at', 'def.param', { name: 'at' }),
        node('a', 'def.shape', { name: 'a' }),
        node('ball', 'sdf.sphere', { radius: 1 }),
        node('move', 'domain.translate', { offset: [0, 0, 0] }),
        node('mix', 'op.smoothUnion', { k: 0.15 }),
        node('o', 'def.output'),
      ],
      edges: [
        edge('r', 'ball', 'radius'),
        edge('ball', 'move', 'shape'),
        edge('at', 'move', 'offset'),
        edge('a', 'mix', 'a'),
        edge('move', 'mix', 'b'),
        edge('mix', 'o', 'shape'),
      ],
      output: 'o',
    },
  };
}

/** "pair": two chain links `gap` apart around `at`, the second turned 90 degrees, capped where the first is. */
export function pairDefinition(): GraphDefinition {
  return {
    id: 'pair',
    name: 'Pair of links',
    params: [
      { name: 'at', type: 'vec3', default: [0, 0, 0] },
      { name: 'gap', type: 'vec3', default: [0.45, 0, 0] },
    ],
    shapes: [],
    graph: {
      nodes: [
        node('at', 'def.param', { name: 'at' }),
        node('gap', 'def.param', { name: 'gap' }),
        node('second', 'value.addVec3'),
        node('l1', 'def.chainLink', { length: 0.2, angle: 0, offset: [0, 0, 0], tint: [0.9, 0.7, 0.2] }),
        node('l2', 'def.chainLink', { length: 0.2, angle: 90, offset: [0, 0, 0], tint: [0.2, 0.6, 0.9] }),
        // The cap's input depends on this definition's param (through l1): it is written inline.
        node('cap', 'def.capped', { r: 0.12, at: [0, 0.3, 0] }),
        node('u', 'op.unionN'),
        node('o', 'def.output'),
      ],
      edges: [
        edge('at', 'l1', 'offset'),
        edge('at', 'second', 'a'),
        edge('gap', 'second', 'b'),
        edge('second', 'l2', 'offset'),
        edge('l1', 'cap', 'a'),
        edge('cap', 'u', 'shapes'),
        edge('l2', 'u', 'shapes'),
        edge('u', 'o', 'shape'),
      ],
      output: 'o',
    },
  };
}

/**
 * A chain of `count` link instances along x (alternately turned 90 degrees), one instance of "capped" on a
 * box and one of "pair", with a ground plane.
 */
export function chainScene(count = 8): SceneDocument {
  const links = Array.from({ length: count }, (_, i) =>
    node(`link${i}`, 'def.chainLink', {
      length: 0.2 + 0.02 * i,
      angle: i % 2 === 0 ? 0 : 90,
      offset: [(i - (count - 1) / 2) * 0.55, 0.5, 0] as Vec3,
      tint: [0.9, 0.3 + 0.05 * i, 0.1] as Vec3,
    }),
  );
  return {
    format: 'sdfgraph',
    version: 2,
    name: 'Chain of links',
    nodes: [
      ...links,
      node('box', 'sdf.box', { size: [0.3, 0.3, 0.3] }),
      node('boxAt', 'domain.translate', { offset: [0, 0.4, -1.2] }),
      node('capped', 'def.capped', { r: 0.25, at: [0, 0.75, -1.2] }),
      node('pair', 'def.pair', { at: [0, 0.5, 1.2], gap: [0.4, 0, 0] }),
      node('ground', 'sdf.plane', { normal: [0, 1, 0], offset: 0 }),
      node('all', 'op.unionN'),
      node('out', 'scene.output'),
    ],
    edges: [
      ...links.map((l) => edge(l.id, 'all', 'shapes')),
      edge('box', 'boxAt', 'shape'),
      edge('boxAt', 'capped', 'a'),
      edge('capped', 'all', 'shapes'),
      edge('pair', 'all', 'shapes'),
      edge('ground', 'all', 'shapes'),
      edge('all', 'out', 'shape'),
    ],
    output: 'out',
    camera: { eye: [0, 2.5, 4.5], target: [0, 0.4, 0], fov: 45 },
    definitions: [chainLinkDefinition(), cappedDefinition(), pairDefinition()],
  };
}
