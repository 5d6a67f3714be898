import Module from 'manifold-3d';
import type { MeshData } from '../types.js';

let wasm: Awaited<ReturnType<typeof Module>> | null = null;

/**
 * What manifold-3d makes of a mesh: its status ('NoError' for a closed, oriented 2-manifold; its
 * constructor throws "Not manifold" otherwise), genus and volume. The library is the oracle the issue names.
 */
export async function manifoldCheck(
  mesh: MeshData,
): Promise<{ status: string; genus: number; volume: number; triangles: number }> {
  if (!wasm) {
    wasm = await Module();
    wasm.setup();
  }
  try {
    const m = new wasm.Manifold(new wasm.Mesh({ numProp: 3, vertProperties: mesh.positions, triVerts: mesh.indices }));
    const out = { status: String(m.status()), genus: m.genus(), volume: m.volume(), triangles: m.numTri() };
    m.delete();
    return out;
  } catch (e) {
    return { status: String((e as Error).message ?? e), genus: NaN, volume: NaN, triangles: 0 };
  }
}
