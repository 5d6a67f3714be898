import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import type { GraphNode, SceneDocument } from '@sdfgraph/graph';

const node = (id: string, kind: string, params: GraphNode['params'] = {}): GraphNode => ({
  id,
  kind,
  params,
  position: { x: 0, y: 0 },
});

/** A scene of one primitive (for the meshing tests). */
export function single(kind: string, params: GraphNode['params'] = {}): SceneDocument {
  return {
    format: 'sdfgraph',
    version: 1,
    name: kind,
    nodes: [node('s', kind, params), node('out', 'scene.output')],
    edges: [{ from: { node: 's', port: 'out' }, to: { node: 'out', port: 'shape' } }],
    output: 'out',
  } as SceneDocument;
}

/** A preset's scene file. */
export function preset(name: string): SceneDocument {
  return JSON.parse(
    readFileSync(join(__dirname, '../../../presets/scenes', `${name}.sdfgraph.json`), 'utf8'),
  ) as SceneDocument;
}

/** The document with one param of every node of `kind` set to `value`. */
export function withParam(doc: SceneDocument, kind: string, param: string, value: number): SceneDocument {
  return {
    ...doc,
    nodes: doc.nodes.map((n) => (n.kind === kind ? { ...n, params: { ...n.params, [param]: value } } : n)),
  };
}
