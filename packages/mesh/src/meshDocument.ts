import type { SceneDocument } from '@sdfgraph/graph';
import { boundsOf, checkBounds, checkResolution, objectsField } from './bounds.js';
import { dualContour, type RawMesh } from './dualContour.js';
import { checkAborted, makeGrid } from './grid.js';
import { sampleBlocks } from './sampling.js';
import { pointField } from './hermite.js';
import { marchingCubes } from './marchingCubes.js';
import { cpuSampler } from './sampler.js';
import { isClosedManifold, vertexNormals } from './topology.js';
import { DEFAULT_RESOLUTION, MeshError, type MeshData, type MeshOptions, type MeshStats } from './types.js';

/**
 * Meshes a scene's objects (the ground plane left out) inside `bounds` (default sceneBounds):
 * samples the field on the blocks that can hold surface, then contours it by dual contouring
 * (sharp edges, default) or marching cubes. The mesh is closed wherever the box cuts the shape.
 * Rejects with MeshError: 'invalid' (does not compile), 'unbounded' (no bound and no `bounds`),
 * 'resolution' (out of range, or no surface found at it), 'bounds', 'cancelled' (the signal was aborted).
 *
 * @example
 * const { mesh, stats } = await meshDocument(doc, { resolution: 64 });
 * const stl = await writeMesh(mesh, 'stl');
 */
export async function meshDocument(
  doc: SceneDocument,
  options: MeshOptions = {},
): Promise<{ mesh: MeshData; stats: MeshStats }> {
  const t0 = performance.now();
  const resolution = checkResolution(options.resolution ?? DEFAULT_RESOLUTION);
  const field = objectsField(doc, options.time ?? 0);
  const box = options.bounds ? checkBounds(options.bounds) : boundsOf(field);
  const grid = makeGrid(box, resolution);
  const sampler = options.sampler ?? cpuSampler(field);
  const progress = (f: number) => options.onProgress?.(Math.min(1, Math.max(0, f)));
  progress(0);
  const { blocks, sampled } = await sampleBlocks(
    grid,
    sampler,
    field.lipschitz,
    (f) => progress(0.7 * f),
    options.signal,
  );
  checkAborted(options.signal);
  progress(0.7);
  const points = pointField(grid, sampler);
  const raw: RawMesh =
    options.method === 'marching-cubes'
      ? await marchingCubes(grid, blocks, points)
      : await dualContour(grid, blocks, points);
  checkAborted(options.signal);
  if (raw.indices.length === 0) {
    const cell = grid.step.toPrecision(3);
    throw new MeshError(
      'resolution',
      `No surface was found at resolution ${resolution} (cells of ${cell}): the shape's parts are thinner than a ` +
        `cell, or the bounds hold none of it. Raise the resolution or give smaller bounds.`,
    );
  }
  progress(0.9);
  const mesh = finish(raw, options.colors === false ? null : field.material);
  progress(1);
  const vertices = mesh.positions.length / 3;
  const stats: MeshStats = {
    triangles: mesh.indices.length / 3,
    vertices,
    closed: isClosedManifold(mesh.indices, vertices),
    seconds: (performance.now() - t0) / 1000,
    cellsSampled: sampled,
    bounds: box,
  };
  return { mesh, stats };
}

/** Float32 positions, vertex normals and, given a material function, linear-rgb vertex colours. */
function finish(raw: RawMesh, material: ((x: number, y: number, z: number) => number[]) | null): MeshData {
  const positions = Float32Array.from(raw.positions);
  const mesh: MeshData = { positions, normals: vertexNormals(raw.positions, raw.indices), indices: raw.indices };
  if (material) {
    const colors = new Float32Array(positions.length);
    for (let v = 0; v < positions.length; v += 3)
      colors.set(material(raw.positions[v], raw.positions[v + 1], raw.positions[v + 2]).slice(0, 3), v);
    mesh.colors = colors;
  }
  return mesh;
}
