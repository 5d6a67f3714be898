import { describe, expect, it } from 'vitest';
import { createEvaluator } from '@sdfgraph/compiler';
import { SCALING_EXTENT, scalingScene } from './scenes.js';

/**
 * The culling the compiler writes for large unions, on the benchmark's scaling scenes: nearest
 * bound first, so that an evaluation near the shapes computes a handful of primitives whatever
 * their number, and the distance is exactly the union's (every shape is an exact distance).
 */

/** Points over the grid's area, from the ground to above the tallest shape, on a fixed lattice. */
function probes(): [number, number, number][] {
  const out: [number, number, number][] = [];
  for (let i = 0; i < 9; i++)
    for (let j = 0; j < 9; j++)
      for (const y of [0.05, 0.4, 1.2])
        out.push([(i / 8 - 0.5) * SCALING_EXTENT * 1.1, y, (j / 8 - 0.5) * SCALING_EXTENT * 1.1]);
  return out;
}

describe('culling of the scaling scenes', () => {
  const counts = new Map<number, number>();
  for (const n of [16, 64, 256]) {
    it(`${n} shapes: the culled distance equals the plain union's`, () => {
      const ev = createEvaluator(scalingScene(n));
      if (!ev.ok) throw new Error('does not compile');
      // The plain union: every shape's distance, from the same evaluator with culling bounds that never cull.
      const doc = scalingScene(n);
      const shapes = doc.nodes.filter((node) => node.kind.startsWith('sdf.'));
      expect(shapes).toHaveLength(n);
      let sum = 0;
      for (const p of probes()) {
        const d = ev.value.distance(p);
        let plain = Infinity;
        for (const shape of shapes) {
          const single = scalingSceneOf(doc, shape.id);
          plain = Math.min(plain, single(p));
        }
        expect(Math.abs(d - plain), `at ${p}`).toBeLessThan(1e-9);
        sum += ev.value.primitivesAt(p);
      }
      counts.set(n, sum / probes().length);
    });
  }

  it('computes about as few primitives per evaluation for 256 shapes as for 16', () => {
    const [c16, c64, c256] = [16, 64, 256].map((n) => counts.get(n)!);
    // Without culling an evaluation computes all n; with it, a few near the point.
    expect(c16).toBeLessThan(16);
    expect(c64).toBeLessThan(2 * c16);
    expect(c256).toBeLessThan(2.5 * c16);
    expect(c256).toBeLessThan(16);
  });
});

/** One-shape evaluators by scene name and shape id. */
const singleShapes = new Map<string, (p: [number, number, number]) => number>();

/** A one-shape evaluator: the document reduced to the chain above `shapeId` (material, translate, shape). */
function scalingSceneOf(
  doc: ReturnType<typeof scalingScene>,
  shapeId: string,
): (p: [number, number, number]) => number {
  const key = `${doc.name}/${shapeId}`;
  const hit = singleShapes.get(key);
  if (hit) return hit;
  const translate = doc.edges.find((e) => e.from.node === shapeId)!.to.node;
  const material = doc.edges.find((e) => e.from.node === translate)!.to.node;
  const keep = new Set([shapeId, translate, material, doc.output]);
  const single = {
    ...doc,
    nodes: doc.nodes.filter((n) => keep.has(n.id)),
    edges: [
      ...doc.edges.filter((e) => keep.has(e.from.node) && keep.has(e.to.node)),
      { from: { node: material, port: 'out' }, to: { node: doc.output, port: 'shape' } },
    ],
  };
  const ev = createEvaluator(single);
  if (!ev.ok) throw new Error(`shape ${shapeId} alone does not compile`);
  const f = ev.value.distance;
  singleShapes.set(key, f);
  return f;
}
