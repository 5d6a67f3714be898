import {
  definitionCatalog,
  documentCatalog,
  type GraphDefinition,
  type SceneDocument,
  type Vec3,
} from '@sdfgraph/graph';
import { CATALOG } from '@sdfgraph/compiler';
import { ground, SceneBuilder } from '../builder.js';

/** Half length, ring radius and wire radius of one link (Quilez's sdLink). */
const LINK = { halfLength: 0.14, majorRadius: 0.17, minorRadius: 0.045 };
/** Distance between the centres of neighbouring links: the inside length less one wire's thickness. */
const PITCH = 2 * (LINK.halfLength + LINK.majorRadius - LINK.minorRadius) - 2 * LINK.minorRadius;
const LINKS = 11;

/**
 * The "link" definition: one chain link lying along x, turned by `twist` degrees about its own axis (0 or
 * 90 alternately, so that neighbours interlock), tilted by `tilt` degrees about z to follow the chain's
 * curve, moved to `at` and coloured `tint`.
 */
function linkDefinition(): GraphDefinition {
  const head: GraphDefinition = {
    id: 'link',
    name: 'Chain link',
    doc: 'One metal link of a chain: twist about its own axis, tilt along the curve, position and colour.',
    params: [
      { name: 'twist', type: 'float', default: 0, min: -180, max: 180 },
      { name: 'tilt', type: 'float', default: 0, min: -90, max: 90 },
      { name: 'at', type: 'vec3', default: [0, 0, 0] },
      { name: 'tint', type: 'color', default: [0.75, 0.72, 0.68] },
    ],
    shapes: [],
    graph: { nodes: [], edges: [], output: '' },
  };
  const b = new SceneBuilder('link', definitionCatalog(CATALOG, { definitions: [head] }, head));
  const param = (name: string) => b.node('def.param', { name }, name);
  const link = b.node('sdf.link', LINK);
  // sdLink is long along y; twist turns it about that axis, then a quarter turn about z more than the tilt
  // lays it along the chain (one rotation for both).
  const twisted = b.wrap('domain.rotate', { axis: [0, 1, 0] }, link);
  b.connect(param('twist'), twisted, 'angle');
  const turn = b.node('value.add', { b: 90 });
  b.connect(param('tilt'), turn, 'a');
  const tilted = b.wrap('domain.rotate', { axis: [0, 0, 1] }, twisted);
  b.connect(turn, tilted, 'angle');
  const coloured = b.wrap('mat.material', { reflectivity: 0.2, roughness: 0.3, metalness: 0.8 }, tilted);
  b.connect(param('tint'), coloured, 'color');
  const placed = b.wrap('domain.translate', {}, coloured);
  b.connect(param('at'), placed, 'offset');
  return { ...head, graph: b.graph(placed) };
}

/** Catenary parameter a of y = a cosh(x / a) (Huygens): the larger, the flatter the chain hangs. */
const CATENARY = 4;
/** Height of the chain's ends (the posts' tops are a little higher). */
const TOP = 1.5;

/**
 * Centres and slopes of the links of a chain hanging on the catenary through (±end, TOP): one PITCH apart
 * along the curve, whose arc length from the lowest point is s = a sinh(x / a).
 */
function chainPoints(): { at: Vec3; tilt: number }[] {
  const a = CATENARY;
  const end = a * Math.asinh((((LINKS - 1) / 2) * PITCH) / a);
  const round = (v: number) => Math.round(v * 1000) / 1000;
  return Array.from({ length: LINKS }, (_, i) => {
    const x = a * Math.asinh(((i - (LINKS - 1) / 2) * PITCH) / a);
    const y = TOP - a * (Math.cosh(end / a) - Math.cosh(x / a));
    return { at: [round(x), round(y), 0], tilt: round((Math.atan(Math.sinh(x / a)) * 180) / Math.PI) };
  });
}

/** A chain of link instances hanging between two posts: one definition, eleven instances. */
export function hangingChain(): SceneDocument {
  const def = linkDefinition();
  const b = new SceneBuilder('Hanging chain', documentCatalog(CATALOG, { definitions: [def] }));
  const links = chainPoints().map(({ at, tilt }, i) =>
    b.node('def.link', {
      twist: i % 2 === 0 ? 0 : 90,
      tilt,
      at,
      tint: [0.78 - 0.02 * i, 0.7 - 0.01 * i, 0.6 + 0.01 * i],
    }),
  );
  const span = CATENARY * Math.asinh((((LINKS - 1) / 2) * PITCH) / CATENARY) + 0.2;
  const post = (x: number) =>
    b.wrap(
      'domain.translate',
      { offset: [x, 0.8, 0] },
      b.wrap(
        'mat.material',
        { color: [0.35, 0.22, 0.12], roughness: 0.8 },
        b.node('sdf.cappedCylinder', { halfHeight: 0.8, radius: 0.07 }),
      ),
    );
  const root = b.union(ground(b), post(-span), post(span), ...links);
  const doc = b.build(root, { eye: [0, 1.7, 5.1], target: [0, 0.9, 0], fov: 45 });
  return { ...doc, version: 2, definitions: [def] };
}
