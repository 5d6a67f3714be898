import {
  addNode,
  connect,
  CURRENT_VERSION,
  OUTPUT_KIND,
  setParam,
  type Catalog,
  type ParamValue,
  type RenderSettings,
  type SceneDocument,
} from '@sdfgraph/graph';

interface Spec {
  id: string;
  kind: string;
  x: number;
  y: number;
  params?: Record<string, ParamValue>;
}

const NODES: Spec[] = [
  { id: 'sphere1', kind: 'sdf.sphere', x: 0, y: 0, params: { radius: 0.8 } },
  { id: 'box1', kind: 'sdf.box', x: 0, y: 150, params: { size: [0.55, 0.55, 0.55] } },
  { id: 'translate1', kind: 'domain.translate', x: 230, y: 150, params: { offset: [0.85, 0, 0] } },
  { id: 'smoothUnion1', kind: 'op.smoothUnion', x: 460, y: 40, params: { k: 0.35 } },
  { id: 'material1', kind: 'mat.material', x: 680, y: 40, params: { color: [0.9, 0.42, 0.16], reflectivity: 0.1 } },
  { id: 'plane1', kind: 'sdf.plane', x: 460, y: 260, params: { offset: -0.8 } },
  { id: 'union1', kind: 'op.union', x: 900, y: 140 },
  { id: 'output', kind: OUTPUT_KIND, x: 1110, y: 160 },
];

const EDGES: [string, string, string][] = [
  ['box1', 'translate1', 'shape'],
  ['sphere1', 'smoothUnion1', 'a'],
  ['translate1', 'smoothUnion1', 'b'],
  ['smoothUnion1', 'material1', 'shape'],
  ['material1', 'union1', 'a'],
  ['plane1', 'union1', 'b'],
  ['union1', 'output', 'shape'],
];

/**
 * How a new scene looks: physically based lighting under a gradient sky, with ambient light and fog
 * matched to it (files from before version 2 keep the paper's classic lighting: the v1 migration).
 */
export const NEW_SCENE_RENDER: RenderSettings = {
  lighting: 'pbr',
  sky: true,
  ambient: 0.3,
  fogDensity: 0.02,
  fogColor: [0.5, 0.6, 0.75],
};

/** A scene with only the Scene Output node. */
export function emptyScene(): SceneDocument {
  return {
    format: 'sdfgraph',
    version: CURRENT_VERSION,
    name: 'Untitled',
    nodes: [{ id: 'output', kind: OUTPUT_KIND, params: {}, position: { x: 400, y: 100 } }],
    edges: [],
    output: 'output',
    render: { ...NEW_SCENE_RENDER },
  };
}

/**
 * The scene a first visit opens: a sphere smooth-unioned with a box over a ground plane. Built through
 * the graph operations, so params come from the catalog; kinds the catalog lacks are left out.
 */
export function defaultScene(catalog: Catalog): SceneDocument {
  let doc: SceneDocument = {
    format: 'sdfgraph',
    version: CURRENT_VERSION,
    name: 'Sphere and box',
    nodes: [],
    edges: [],
    output: 'output',
    camera: { eye: [3.2, 2.2, 4.2], target: [0.3, 0, 0], fov: 45 },
    render: { ...NEW_SCENE_RENDER },
  };
  for (const n of NODES) {
    const r = addNode(doc, catalog, n.kind, { x: n.x, y: n.y }, n.id);
    if (!r.ok) continue;
    doc = r.doc;
    for (const [name, value] of Object.entries(n.params ?? {})) {
      const p = setParam(doc, catalog, n.id, name, value);
      if (p.ok) doc = p.doc;
    }
  }
  for (const [from, to, port] of EDGES) {
    const r = connect(doc, catalog, { node: from, port: 'out' }, { node: to, port });
    if (r.ok) doc = r.doc;
  }
  return doc;
}
