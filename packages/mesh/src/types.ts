/** File formats writeMesh produces: STL (geometry only), OBJ and PLY (vertex colours), binary glTF. */
export type MeshFormat = 'stl' | 'obj' | 'ply' | 'glb';

/** Every format, for flags and menus. */
export const MESH_FORMATS: readonly MeshFormat[] = ['stl', 'obj', 'ply', 'glb'];

export type Point = [number, number, number];

/** An axis-aligned box. */
export interface Box {
  min: Point;
  max: Point;
}

/**
 * Evaluates a scene's distance field (the CPU evaluator by default; the editor may pass a GPU one).
 * The mesher calls `sample` once for the coarse grid of block centres, then once per block that may
 * hold surface; `samplePoints`, when present, for the crossing points and their gradients (without
 * it the mesher takes gradients from the grid, which rounds sharp edges).
 */
export interface FieldSampler {
  /** Fills `out` (n[0]*n[1]*n[2] floats, x fastest) with scene distances at origin + step*(i,j,k). */
  sample(origin: Point, step: number, n: Point, out: Float32Array): Promise<void> | void;
  /** Fills `out[i]` with the distance at (points[3i], points[3i+1], points[3i+2]). */
  samplePoints?(points: Float64Array, out: Float64Array): Promise<void> | void;
}

/** Options of meshDocument. */
export interface MeshOptions {
  /** Cells along the longest side of the bounds (default 128, MIN_RESOLUTION..MAX_RESOLUTION). */
  resolution?: number;
  /** The box to mesh; default sceneBounds(doc). The surface is closed where the box cuts it. */
  bounds?: Box;
  /** Animation time of the `value.time` nodes (default 0). */
  time?: number;
  /** Vertex colours from the scene's materials (default true). */
  colors?: boolean;
  /** Dual contouring keeps sharp edges (default); marching cubes for comparison. */
  method?: 'dual-contouring' | 'marching-cubes';
  /** Where distances come from (default: the CPU field of the scene at `time`). */
  sampler?: FieldSampler;
  /** Called with the fraction done, 0..1, a few hundred times at most. */
  onProgress?: (fraction: number) => void;
  /** Aborting it stops the mesher with MeshError('cancelled'). */
  signal?: AbortSignal;
}

/** An indexed triangle mesh: counter-clockwise triangles seen from outside. */
export interface MeshData {
  positions: Float32Array;
  normals: Float32Array;
  /** Linear rgb in 0..1, three floats a vertex. */
  colors?: Float32Array;
  indices: Uint32Array;
}

/** What meshDocument reports beside the mesh. */
export interface MeshStats {
  triangles: number;
  vertices: number;
  /** Every edge in exactly two triangles, in opposite directions (a closed, oriented 2-manifold). */
  closed: boolean;
  seconds: number;
  /** Grid points whose distance was sampled (block centres included). */
  cellsSampled: number;
  bounds: Box;
}

/** Why meshing was refused or stopped. */
export type MeshErrorCode = 'invalid' | 'unbounded' | 'resolution' | 'bounds' | 'cancelled';

/** A user-facing meshing failure: `message` says what is wrong and what to do. */
export class MeshError extends Error {
  constructor(
    readonly code: MeshErrorCode,
    message: string,
  ) {
    super(message);
    this.name = 'MeshError';
  }
}

/** Resolution limits: below 4 no closed mesh of a bounded shape, above 2048 the block grid outgrows memory. */
export const MIN_RESOLUTION = 4;
export const MAX_RESOLUTION = 2048;
export const DEFAULT_RESOLUTION = 128;
