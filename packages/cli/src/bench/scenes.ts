import { migrateDocument, type GraphEdge, type GraphNode, type SceneDocument, type Vec3 } from '@sdfgraph/graph';

/**
 * Generated scenes for the benchmark: unions of many small shapes (to measure how the culling
 * bounds of packages/compiler/src/plan/cullPlan.ts scale) and a large graph for compile time.
 */

/** Interleaves the bits of x and y (each < 2^16): the Morton (Z-order) index of a grid cell. */
export function mortonIndex(x: number, y: number): number {
  const spread = (v: number) => {
    v &= 0xffff;
    v = (v | (v << 8)) & 0x00ff00ff;
    v = (v | (v << 4)) & 0x0f0f0f0f;
    v = (v | (v << 2)) & 0x33333333;
    v = (v | (v << 1)) & 0x55555555;
    return v;
  };
  return (spread(x) | (spread(y) << 1)) >>> 0;
}

/** Cells of a side x side grid in Morton order, so that consecutive cells are close in space. */
export function mortonCells(side: number): [number, number][] {
  const cells: [number, number][] = [];
  for (let y = 0; y < side; y++) for (let x = 0; x < side; x++) cells.push([x, y]);
  return cells.sort((a, b) => mortonIndex(a[0], a[1]) - mortonIndex(b[0], b[1]));
}

/** Builds a document from nodes; ids are short and unique, positions a simple grid. */
class DocBuilder {
  readonly nodes: GraphNode[] = [];
  readonly edges: GraphEdge[] = [];
  private n = 0;

  node(kind: string, params: GraphNode['params'] = {}): string {
    const id = `n${this.n++}`;
    this.nodes.push({ id, kind, params, position: { x: (this.n % 20) * 200, y: Math.floor(this.n / 20) * 120 } });
    return id;
  }

  wire(from: string, to: string, port: string): string {
    this.edges.push({ from: { node: from, port: 'out' }, to: { node: to, port } });
    return to;
  }

  wrap(kind: string, params: GraphNode['params'], child: string): string {
    return this.wire(child, this.node(kind, params), 'shape');
  }

  doc(name: string, root: string, camera: SceneDocument['camera']): SceneDocument {
    const out = this.node('scene.output');
    this.wire(root, out, 'shape');
    // Written as version 1 (the params these scenes were measured with), then migrated like a v1 file: the
    // materials gain the version 2 defaults and the lighting stays classic, so the benchmark keeps its scenes.
    const v1 = { format: 'sdfgraph', version: 1, name, nodes: this.nodes, edges: this.edges, output: out, camera };
    const migrated = migrateDocument(v1);
    if (!migrated.ok) throw new Error(migrated.error.message);
    return migrated.doc as unknown as SceneDocument;
  }
}

const SHAPES = ['sdf.sphere', 'sdf.box', 'sdf.torus', 'sdf.roundBox'] as const;

/** Params of shape `i` sized to fit a cell of width `cell`. */
function shapeParams(kind: (typeof SHAPES)[number], cell: number): GraphNode['params'] {
  const r = 0.3 * cell;
  switch (kind) {
    case 'sdf.sphere':
      return { radius: r };
    case 'sdf.box':
      return { size: [r * 0.8, r * 0.8, r * 0.8] };
    case 'sdf.torus':
      return { majorRadius: r * 0.75, minorRadius: r * 0.3 };
    case 'sdf.roundBox':
      return { size: [r * 0.7, r * 0.7, r * 0.7], radius: r * 0.15 };
  }
}

/** The extent of the scaling scenes' grid: always the same area, so only the shape count changes. */
export const SCALING_EXTENT = 8;

/**
 * A union of `count` (a power of 4) shapes on a square grid over the same 8 x 8 area, in Morton order,
 * each translated, coloured and of one of four kinds. Bounded (no ground plane), so the scene's
 * bounding sphere applies too. The camera sees the whole grid from above at 45 degrees.
 */
export function scalingScene(count: number): SceneDocument {
  const side = Math.round(Math.sqrt(count));
  if (side * side !== count) throw new Error(`scalingScene: ${count} is not a square`);
  const b = new DocBuilder();
  const cell = SCALING_EXTENT / side;
  const union = b.node('op.unionN');
  mortonCells(side).forEach(([x, y], i) => {
    const kind = SHAPES[(x + 2 * y) % SHAPES.length];
    const centre: Vec3 = [
      (x + 0.5) * cell - SCALING_EXTENT / 2,
      0.35 * cell * (1 + ((x * 7 + y * 3) % 3)),
      (y + 0.5) * cell - SCALING_EXTENT / 2,
    ];
    const shape = b.node(kind, shapeParams(kind, cell));
    const placed = b.wrap('domain.translate', { offset: centre }, shape);
    const hue = (i * 0.618034) % 1;
    const painted = b.wrap('mat.material', { color: [0.4 + 0.5 * hue, 0.5, 0.9 - 0.5 * hue], reflectivity: 0 }, placed);
    b.wire(painted, union, 'shapes');
  });
  return b.doc(`Scaling: ${count} shapes`, union, { eye: [0, 7.5, 9.5], target: [0, 0, 0], fov: 45 });
}

/**
 * A graph of exactly `nodes` nodes (at least 8) for the TypeScript compile-time check: a union of
 * material(translate(primitive)) chains, some pairs smooth-blended, plus the output node.
 */
export function largeGraph(nodes = 500): SceneDocument {
  const b = new DocBuilder();
  const union = b.node('op.unionN');
  // union + output = 2; each chain is 3 nodes; a smooth union of two chains adds 1.
  let left = nodes - 2;
  let i = 0;
  const chain = () => {
    const kind = SHAPES[i % SHAPES.length];
    const shape = b.node(kind, shapeParams(kind, 0.5));
    const placed = b.wrap(
      'domain.translate',
      { offset: [(i % 16) * 0.6 - 4.8, 0.3, Math.floor(i / 16) * 0.6 - 4.8] },
      shape,
    );
    i++;
    return b.wrap('mat.material', { color: [0.8, 0.4, 0.2], reflectivity: 0 }, placed);
  };
  while (left > 0) {
    if (left >= 7 && i % 5 === 0) {
      const blend = b.node('op.smoothUnion', { k: 0.1 });
      b.wire(chain(), blend, 'a');
      b.wire(chain(), blend, 'b');
      b.wire(blend, union, 'shapes');
      left -= 7;
    } else if (left >= 3) {
      b.wire(chain(), union, 'shapes');
      left -= 3;
    } else {
      // 1 or 2 left: round the count with an empty-input-free modifier on the last chain's shape.
      const last = b.edges.pop()!;
      let top = last.from.node;
      for (let k = 0; k < left; k++) top = b.wrap('domain.translate', { offset: [0, 0, 0] }, top);
      b.wire(top, union, 'shapes');
      left = 0;
    }
  }
  return b.doc(`Large graph (${nodes} nodes)`, union, { eye: [0, 6, 9], target: [0, 0, 0], fov: 45 });
}
