import type { SceneDocument } from '@sdfgraph/graph';
import type { Box, MeshStats } from '@sdfgraph/mesh';
import type { ExportRequest, MeshReply, MeshRequest, SamplerUsed } from './protocol';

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

type Answer = Extract<MeshReply, { type: 'bounds' | 'estimate' }>;
interface ExportJob {
  resolve(e: MeshExport): void;
  reject(e: Error): void;
  onProgress?(fraction: number): void;
}

/**
 * The dialog's link to its mesh worker (meshWorker.ts): quick answers by request id, and one export
 * at a time. Aborting an export terminates the worker at once, whatever it is doing (the next
 * request starts a fresh one), so a cancelled export leaves nothing running.
 */
export class MeshWorkerClient {
  private worker: Worker | null = null;
  private seq = 0;
  private readonly answers = new Map<number, (a: Answer) => void>();
  private job: ExportJob | null = null;

  /** The scene's bound, or the reason it has none. */
  bounds(doc: SceneDocument, time: number): Promise<{ box: Box | null; problem: string | null }> {
    return this.ask<Extract<Answer, { type: 'bounds' }>>({ type: 'bounds', id: ++this.seq, doc, time });
  }

  /** The mesher's triangle estimate, or null where it has none. */
  async estimate(doc: SceneDocument, resolution: number, bounds: Box): Promise<number | null> {
    return (
      await this.ask<Extract<Answer, { type: 'estimate' }>>({
        type: 'estimate',
        id: ++this.seq,
        doc,
        resolution,
        bounds,
      })
    ).triangles;
  }

  /** Meshes and writes the file; rejects with MeshExportError, or an AbortError once `signal` aborts. */
  export(
    req: Omit<ExportRequest, 'type'>,
    options: { onProgress?(fraction: number): void; signal?: AbortSignal } = {},
  ): Promise<MeshExport> {
    const { signal } = options;
    return new Promise((resolve, reject) => {
      if (signal?.aborted) return reject(cancelled());
      const onAbort = () => {
        this.stop();
        reject(cancelled());
      };
      signal?.addEventListener('abort', onAbort, { once: true });
      const settle = (f: () => void) => {
        signal?.removeEventListener('abort', onAbort);
        this.job = null;
        f();
      };
      this.job = {
        resolve: (e) => settle(() => resolve(e)),
        reject: (e) => settle(() => reject(e)),
        onProgress: options.onProgress,
      };
      this.post({ type: 'export', ...req });
    });
  }

  /** Terminates the worker; pending answers and an export under way are dropped. */
  stop(): void {
    this.worker?.terminate();
    this.worker = null;
    this.answers.clear();
    this.job = null;
  }

  private ask<A extends Answer>(req: Extract<MeshRequest, { id: number }>): Promise<A> {
    return new Promise((resolve) => {
      this.answers.set(req.id, resolve as (a: Answer) => void);
      this.post(req);
    });
  }

  private post(req: MeshRequest): void {
    this.worker ??= this.start();
    this.worker.postMessage(req);
  }

  private start(): Worker {
    const worker = new Worker(new URL('./meshWorker.ts', import.meta.url), { type: 'module', name: 'sdfgraph-mesh' });
    worker.onmessage = (e: MessageEvent<MeshReply>) => {
      const m = e.data;
      if (m.type === 'bounds' || m.type === 'estimate') {
        this.answers.get(m.id)?.(m);
        this.answers.delete(m.id);
      } else if (m.type === 'progress') this.job?.onProgress?.(m.fraction);
      else if (m.type === 'done') this.job?.resolve({ bytes: m.bytes, stats: m.stats, sampler: m.sampler });
      else this.job?.reject(new MeshExportError(m.code, m.message));
    };
    worker.onerror = (e) => {
      e.preventDefault();
      this.job?.reject(new MeshExportError('internal', `The mesh worker failed: ${e.message || 'it could not start'}`));
      this.stop();
    };
    return worker;
  }
}

const cancelled = () => new DOMException('The export was cancelled.', 'AbortError');
