/**
 * The renderer's mesh-export part without three.js: '@sdfgraph/renderer/mesh', for workers and the
 * headless page. The GPU field sampler (gpuSampler.ts).
 */
export {
  createGpuSampler,
  gpuFieldInput,
  GpuSamplerError,
  type GpuFieldInput,
  type GpuFieldSampler,
  type GpuSamplerOptions,
} from './gpuSampler.js';
