import { availableParallelism } from 'node:os';
import { Worker } from 'node:worker_threads';
import { createSceneField } from '@sdfgraph/compiler';
import type { SceneDocument } from '@sdfgraph/graph';
import { cpuSampler, type FieldSampler } from '@sdfgraph/mesh';

/** Point batches smaller than this stay on the main thread: posting them costs about what it saves. */
const MIN_SPLIT = 2048;

/** Threads that `sdfgraph mesh` uses by default: the cores, at most 4 (the mesher's own work is one thread). */
export const defaultThreads = (): number => Math.max(1, Math.min(4, availableParallelism()));

/** A sampler whose batches of points are shared out, and a close() that ends its workers. */
export interface ThreadedSampler {
  sampler: FieldSampler;
  close(): Promise<void>;
}

/**
 * The CPU field on `threads` threads: this one and threads - 1 worker_threads, each with its own
 * copy of the scene's closures. Every samplePoints batch (the crossings, their gradients, the
 * sub-block samples: most of a mesh's distances) is cut into equal shares, the workers' shares sent
 * to them while this thread computes its own. Grid samples (block centres) stay here. Returns null
 * for one thread or a scene that does not compile (meshDocument then reports it).
 */
export function threadedSampler(doc: SceneDocument, time: number, threads: number): ThreadedSampler | null {
  if (threads <= 1) return null;
  const field = createSceneField(doc, time, { objectsOnly: true });
  if (!field.ok) return null;
  const local = cpuSampler(field.value);
  const url = new URL('./meshFieldWorker.js', import.meta.url);
  const workers = Array.from({ length: threads - 1 }, () => new Worker(url, { workerData: { doc, time } }));
  const waiting = new Map<number, { resolve: (d: Float64Array) => void; reject: (e: Error) => void }>();
  let next = 0;
  for (const w of workers) {
    w.on('message', (m: { id: number; out?: Float64Array; error?: string }) => {
      const p = waiting.get(m.id)!;
      waiting.delete(m.id);
      if (m.out) p.resolve(m.out);
      else p.reject(new Error(`a meshing worker failed: ${m.error}`));
    });
    w.on('error', (e) => {
      for (const p of waiting.values()) p.reject(e);
      waiting.clear();
    });
  }
  const ask = (w: Worker, points: Float64Array) =>
    new Promise<Float64Array>((resolve, reject) => {
      const id = next++;
      waiting.set(id, { resolve, reject });
      w.postMessage({ id, points }, [points.buffer as ArrayBuffer]);
    });
  const sampler: FieldSampler = {
    sample: local.sample,
    async samplePoints(points, out) {
      const n = out.length;
      if (n < MIN_SPLIT) return local.samplePoints!(points, out);
      const share = Math.ceil(n / threads);
      // The workers take the first shares; this thread the last one, while they run.
      const asked = workers.map((w, k) => {
        const from = Math.min(n, k * share);
        const to = Math.min(n, (k + 1) * share);
        return ask(w, points.slice(3 * from, 3 * to)).then((d) => out.set(d, from));
      });
      const mine = Math.min(n, workers.length * share);
      local.samplePoints!(points.subarray(3 * mine), out.subarray(mine));
      await Promise.all(asked);
    },
  };
  return { sampler, close: async () => void (await Promise.all(workers.map((w) => w.terminate()))) };
}
