import {
  defaultParams,
  type GraphEdge,
  type GraphNode,
  type ParamSpec,
  type ParamValue,
  type SceneDocument,
  type Vec3,
} from '@sdfgraph/graph';
import { getKind, signatureOf } from './kinds/registry.js';
import type { KindDef } from './kinds/types.js';

/** How far from the defaults the sample's params sit: 0 = defaults, 1 = a varied set. */
export type SampleVariant = 0 | 1;

const node = (id: string, kind: string, params: Record<string, ParamValue>, x: number, y = 0): GraphNode => ({
  id,
  kind,
  params,
  position: { x: x * 220, y: y * 140 },
});
const edge = (from: string, to: string, port: string): GraphEdge => ({
  from: { node: from, port: 'out' },
  to: { node: to, port },
});

/** A param value away from its default, still inside its range (for the varied sample). */
function varied(spec: ParamSpec): ParamValue {
  const within = (v: number, lo = -Infinity, hi = Infinity) => Math.min(hi, Math.max(lo, v));
  switch (spec.type) {
    case 'float':
      return within(spec.default === 0 ? (spec.step ?? 0.1) * 3 : spec.default * 1.25, spec.min, spec.max);
    case 'int':
      return within(spec.default + 1, spec.min, spec.max);
    case 'bool':
      return !spec.default;
    case 'enum':
      return spec.options[(spec.options.indexOf(spec.default) + 1) % spec.options.length];
    case 'vec3':
      return spec.default.map((c, i) => within(c === 0 ? 0.1 * (i + 1) : c * 1.2, spec.min, spec.max)) as Vec3;
    case 'color':
      return spec.default.map((c) => within(1 - c, 0, 1)) as Vec3;
  }
}

/**
 * A small complete scene that shows one node kind: the kind itself for shapes, applied to a box for
 * domain operators, combining a sphere and a box for combinators, or driving a sphere for values.
 * Used for palette previews and by the per-kind tests.
 */
export function sampleDocument(kindId: string, variant: SampleVariant = 0): SceneDocument {
  const def = getKind(kindId);
  if (!def) throw new Error(`unknown kind ${kindId}`);
  const params = (k: KindDef) =>
    variant === 0 ? defaultParams(signatureOf(k)) : Object.fromEntries(k.params.map((p) => [p.name, varied(p)]));
  const nodes: GraphNode[] = [];
  const edges: GraphEdge[] = [];
  const out = node('out', 'scene.output', {}, 4);
  const matte = { roughness: 0.5, metalness: 0, emission: [0, 0, 0] as Vec3, emissionStrength: 0 };
  const red = node('matA', 'mat.material', { color: [0.9, 0.2, 0.1], reflectivity: 0, ...matte }, 2, 0);
  const blue = node(
    'matB',
    'mat.material',
    {
      color: [0.1, 0.3, 0.9],
      reflectivity: 0.5,
      roughness: 0.2,
      metalness: 0.7,
      emission: [0.2, 0.1, 0],
      emissionStrength: 1.5,
    },
    2,
    1,
  );
  const sphere = node('sphere', 'sdf.sphere', { radius: 0.8 }, 0, 0);
  const box = node('box', 'sdf.box', { size: [0.4, 0.6, 0.5] }, 0, 1);
  const move = node('move', 'domain.translate', { offset: [0.7, 0.2, -0.1] }, 1, 1);
  const self = node('subject', kindId, params(def), 3);
  switch (def.role) {
    case 'primitive':
      nodes.push(self, red, out);
      edges.push(edge('subject', 'matA', 'shape'), edge('matA', 'out', 'shape'));
      break;
    case 'domain':
    case 'material':
      nodes.push(box, self, out);
      edges.push(edge('box', 'subject', 'shape'), edge('subject', 'out', 'shape'));
      break;
    case 'combine':
      nodes.push(sphere, red, box, move, blue, self, out);
      edges.push(edge('sphere', 'matA', 'shape'), edge('box', 'move', 'shape'), edge('move', 'matB', 'shape'));
      edges.push(edge('matA', 'subject', 'a'), edge('matB', 'subject', 'b'), edge('subject', 'out', 'shape'));
      break;
    case 'union':
      nodes.push(
        sphere,
        red,
        box,
        move,
        blue,
        node('ball', 'sdf.sphere', { radius: 0.3 }, 0, 2),
        node('lift', 'domain.translate', { offset: [-0.5, 1, 0.2] }, 1, 2),
        self,
        out,
      );
      edges.push(
        edge('sphere', 'matA', 'shape'),
        edge('box', 'move', 'shape'),
        edge('move', 'matB', 'shape'),
        edge('ball', 'lift', 'shape'),
      );
      edges.push(
        edge('matA', 'subject', 'shapes'),
        edge('matB', 'subject', 'shapes'),
        edge('lift', 'subject', 'shapes'),
        edge('subject', 'out', 'shape'),
      );
      break;
    case 'value': {
      // A float drives the sphere's radius (kept positive by adding 1.5); vectors drive an offset; colours a material.
      nodes.push(self);
      if (def.output === 'float') {
        nodes.push(node('base', 'value.add', { a: 1.5, b: 0 }, 4, 1), sphere, out);
        edges.push(edge('subject', 'base', 'b'), edge('base', 'sphere', 'radius'), edge('sphere', 'out', 'shape'));
      } else if (def.output === 'vec3') {
        nodes.push(sphere, move, out);
        edges.push(edge('subject', 'move', 'offset'), edge('sphere', 'move', 'shape'), edge('move', 'out', 'shape'));
      } else {
        nodes.push(sphere, red, out);
        edges.push(edge('subject', 'matA', 'color'), edge('sphere', 'matA', 'shape'), edge('matA', 'out', 'shape'));
      }
      break;
    }
    case 'output':
      nodes.push(sphere, out);
      edges.push(edge('sphere', 'out', 'shape'));
      break;
  }
  for (const n of nodes) if (n.id === 'out') n.position = { x: 5 * 220, y: 0 };
  return { format: 'sdfgraph', version: 1, name: `${def.title} sample`, nodes, edges, output: 'out' };
}
