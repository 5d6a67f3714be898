import type { MeshStats } from '@sdfgraph/mesh';
import type { MeshReply, MeshRequest, SamplerUsed } from './protocol';

/** A finished export: the file's bytes and what the mesher reports. */
export interface MeshExport {
  bytes: Uint8Array;
  stats: MeshStats;
  sampler: SamplerUsed;
}

/** A failed export, with the mesher's code ('unbounded', 'resolution', ...) and its message. */
export class MeshExportError extends Error {
  constructor(
    readonly code: string,
    message: string,
  ) {
    super(message);
  }
}

/**
 * Runs one export in a fresh worker (meshWorker.ts). Aborting `signal` terminates the worker at once,
 * whatever it is doing, and rejects with an AbortError; a worker is never reused, so a cancelled
 * export leaves nothing behind.
 */
export function runMeshExport(req: Omit<MeshRequest, 'type'>, options: { onProgress?(fraction: number): void; signal?: AbortSignal } = {}): Promise<MeshExport> {
  return new Promise((resolve, reject) => {
    if (options.signal?.aborted) return reject(new DOMException('The export was cancelled.', 'AbortError'));
    const worker = new Worker(new URL('./meshWorker.ts', import.meta.url), { type: 'module', name: 'sdfgraph-mesh' });
    const finish = () => {
      worker.terminate();
      options.signal?.removeEventListener('abort', onAbort);
    };
    const onAbort = () => {
      finish();
      reject(new DOMException('The export was cancelled.', 'AbortError'));
    };
    options.signal?.addEventListener('abort', onAbort);
    worker.onmessage = (e: MessageEvent<MeshReply>) => {
      const m = e.data;
      if (m.type === 'progress') return options.onProgress?.(m.fraction);
      finish();
      if (m.type === 'done') resolve({ bytes: m.bytes, stats: m.stats, sampler: m.sampler });
      else reject(new MeshExportError(m.code, m.message));
    };
    worker.onerror = (e) => {
      finish();
      reject(new MeshExportError('internal', `The mesh worker failed: ${e.message || 'it could not start'}`));
    };
    worker.postMessage({ type: 'mesh', ...req } satisfies MeshRequest);
  });
}
