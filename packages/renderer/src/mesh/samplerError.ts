/** Why there is no GPU sampler, or why a sample failed. */
export class GpuSamplerError extends Error {
  constructor(
    readonly code: 'webgl' | 'float-target' | 'shader' | 'invalid' | 'context-lost',
    message: string,
  ) {
    super(message);
    this.name = 'GpuSamplerError';
  }
}
