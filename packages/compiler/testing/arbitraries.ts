import fc from 'fast-check';
import type { GraphEdge, GraphNode, ParamSpec, ParamValue, SceneDocument, Vec3 } from '@sdfgraph/graph';
import { KINDS, type KindDef } from '@sdfgraph/compiler';

/** A random value for a param, inside its spec (fast-check arbitrary). */
export function paramArb(spec: ParamSpec): fc.Arbitrary<ParamValue> {
  const num = (lo: number, hi: number) => fc.double({ min: lo, max: hi, noNaN: true, noDefaultInfinity: true });
  switch (spec.type) {
    case 'float':
      return num(spec.min, Math.min(spec.max, spec.min + 50));
    case 'int':
      return fc.integer({ min: spec.min, max: Math.min(spec.max, spec.min + 3) });
    case 'bool':
      return fc.boolean();
    case 'enum':
      return fc.constantFrom(...spec.options);
    case 'vec3': {
      const lo = spec.min ?? -10;
      const hi = Math.min(spec.max ?? 10, lo + 20);
      return fc.tuple(num(lo, hi), num(lo, hi), num(lo, hi)) as fc.Arbitrary<Vec3>;
    }
    case 'color':
      return fc.tuple(num(0, 1), num(0, 1), num(0, 1)) as fc.Arbitrary<Vec3>;
  }
}

const paramsArb = (k: KindDef): fc.Arbitrary<Record<string, ParamValue>> =>
  fc.record(Object.fromEntries(k.params.map((p) => [p.name, paramArb(p)]))) as fc.Arbitrary<Record<string, ParamValue>>;

type Tree = { kind: KindDef; params: Record<string, ParamValue>; children: Tree[] };
const byRole = (role: KindDef['role']) => KINDS.filter((k) => k.role === role);

/** A random shape tree of bounded depth using every shape-producing role. */
export const treeArb: fc.Arbitrary<Tree> = fc.letrec<{ tree: Tree }>((tie) => ({
  tree: fc.oneof(
    { depthSize: 'small', withCrossShrink: true },
    fc
      .constantFrom(...byRole('primitive'))
      .chain((kind) => paramsArb(kind).map((params) => ({ kind, params, children: [] }))),
    fc
      .constantFrom(...byRole('domain'), ...byRole('material'))
      .chain((kind) => fc.tuple(paramsArb(kind), tie('tree')).map(([params, c]) => ({ kind, params, children: [c] }))),
    fc
      .constantFrom(...byRole('combine'))
      .chain((kind) =>
        fc
          .tuple(paramsArb(kind), tie('tree'), tie('tree'))
          .map(([params, a, b]) => ({ kind, params, children: [a, b] })),
      ),
    fc
      .array(tie('tree'), { minLength: 1, maxLength: 6 })
      .map((children) => ({ kind: byRole('union')[0], params: {}, children })),
  ),
})).tree;

/** Turns a shape tree into a valid document. */
export function treeToDocument(tree: Tree): SceneDocument {
  const nodes: GraphNode[] = [];
  const edges: GraphEdge[] = [];
  const add = (t: Tree, depth: number): string => {
    const id = `n${nodes.length}`;
    nodes.push({ id, kind: t.kind.id, params: t.params, position: { x: -depth * 200, y: nodes.length * 60 } });
    const ports =
      t.kind.role === 'combine' ? ['a', 'b'] : t.kind.role === 'union' ? t.children.map(() => 'shapes') : ['shape'];
    t.children.forEach((c, i) =>
      edges.push({ from: { node: add(c, depth + 1), port: 'out' }, to: { node: id, port: ports[i] } }),
    );
    return id;
  };
  nodes.push({ id: 'out', kind: 'scene.output', params: {}, position: { x: 200, y: 0 } });
  edges.push({ from: { node: add(tree, 0), port: 'out' }, to: { node: 'out', port: 'shape' } });
  return { format: 'sdfgraph', version: 1, nodes, edges, output: 'out' };
}

/** A random valid document. */
export const documentArb: fc.Arbitrary<SceneDocument> = treeArb.map(treeToDocument);
