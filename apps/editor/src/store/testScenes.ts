import type { GraphDefinition, SceneDocument } from '@sdfgraph/graph';
import { emptyScene } from '../defaultScene';

/**
 * Scenes for the store's tests. `largeScene` is the 3.9 MB case: 4,990 labelled spheres and
 * 20,000 edges into one many-input union, 3.9 MB written compactly and 5.9 MB pretty (the pretty form
 * indents every edge over ten lines).
 */
export function largeScene(n = 4990, label = 'é'.repeat(180) + 'x'.repeat(20)): SceneDocument {
  const doc = emptyScene();
  // (Two-byte characters in the label: the byte count, what the file limit counts, is not its length.)
  for (let i = 1; i <= n; i++)
    doc.nodes.push({
      id: `sphere${i}`,
      kind: 'sdf.sphere',
      params: { radius: 1 },
      position: { x: i, y: 2 * i },
      label,
    });
  doc.nodes.push({ id: 'unionN1', kind: 'op.unionN', params: {}, position: { x: 0, y: 0 } });
  for (let i = 0; i < 20000; i++)
    doc.edges.push({ from: { node: `sphere${(i % n) + 1}`, port: 'out' }, to: { node: 'unionN1', port: 'shapes' } });
  return doc;
}

/** A fragment of `count` spheres (what a large clipboard holds). */
export function sphereFragment(count: number) {
  const nodes = Array.from({ length: count }, (_, i) => ({
    id: `s${i}`,
    kind: 'sdf.sphere',
    params: { radius: 1 },
    position: { x: i, y: 0 },
  }));
  return { format: 'sdfgraph-fragment' as const, version: 1 as const, nodes, edges: [] };
}

/** A scene with one definition "blob" (a sphere whose radius is the exposed param `size`) used twice. */
export function blobScene(): SceneDocument {
  const doc = emptyScene();
  const blob: GraphDefinition = {
    id: 'blob',
    name: 'Blob',
    params: [{ name: 'size', type: 'float', default: 0.5, min: 0, max: 2 }],
    shapes: [],
    graph: {
      nodes: [
        { id: 'size', kind: 'def.param', params: { name: 'size' }, position: { x: 0, y: 0 } },
        { id: 'sphere1', kind: 'sdf.sphere', params: { radius: 1 }, position: { x: 200, y: 0 } },
        { id: 'defOut', kind: 'def.output', params: {}, position: { x: 400, y: 0 } },
      ],
      edges: [
        { from: { node: 'size', port: 'out' }, to: { node: 'sphere1', port: 'radius' } },
        { from: { node: 'sphere1', port: 'out' }, to: { node: 'defOut', port: 'shape' } },
      ],
      output: 'defOut',
    },
  };
  doc.definitions = [blob];
  doc.nodes.push(
    { id: 'blob1', kind: 'def.blob', params: { size: 0.5 }, position: { x: -200, y: 0 } },
    { id: 'blob2', kind: 'def.blob', params: { size: 0.8 }, position: { x: -200, y: 100 } },
    { id: 'union1', kind: 'op.union', params: {}, position: { x: 0, y: 0 } },
  );
  doc.edges.push(
    { from: { node: 'blob1', port: 'out' }, to: { node: 'union1', port: 'a' } },
    { from: { node: 'blob2', port: 'out' }, to: { node: 'union1', port: 'b' } },
    { from: { node: 'union1', port: 'out' }, to: { node: doc.output, port: 'shape' } },
  );
  return doc;
}
