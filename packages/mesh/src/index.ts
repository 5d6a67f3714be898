export { meshDocument } from './meshDocument.js';
export { sceneBounds, estimateTriangles, checkBounds, checkResolution } from './bounds.js';
export { writeMesh } from './writers.js';
export { cpuSampler } from './sampler.js';
export { isClosedManifold, eulerCharacteristic, volumeAndArea } from './topology.js';
export {
  MeshError,
  MESH_FORMATS,
  MIN_RESOLUTION,
  MAX_RESOLUTION,
  DEFAULT_RESOLUTION,
  type MeshFormat,
  type Box,
  type Point,
  type FieldSampler,
  type MeshOptions,
  type MeshData,
  type MeshStats,
  type MeshErrorCode,
} from './types.js';
