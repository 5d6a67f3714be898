/**
 * The mesh export's worker: meshes the scene (@sdfgraph/mesh) and writes the file off the page's
 * thread, so the editor answers input however long a mesh takes. The field is sampled on the GPU
 * (an OffscreenCanvas WebGL2 context of the worker's own) where that works, else on the CPU. The
 * GPU's float32 points cost no accuracy here: on csg-showcase and paper-menger at 64 the worst vertex
 * is 0.039 / 0.047 cells off the surface either way (scripts/benchMeshGpu.mjs --points gpu|cpu).
 * It also answers the dialog's quick questions (bounds, triangle estimate), which take CPU distances.
 * Cancel terminates the worker (meshClient.ts), so nothing here waits on a flag.
 */
import { estimateTriangles, meshDocument, sceneBounds, writeMesh, MeshError } from '@sdfgraph/mesh';
import { createGpuSampler, type GpuFieldSampler } from '@sdfgraph/renderer/mesh';
import type { ExportRequest, MeshReply, MeshRequest, SamplerUsed } from './protocol';

// The editor's tsconfig has the DOM library, not the worker one: the worker scope as used here.
const scope = self as unknown as {
  onmessage: ((e: MessageEvent<MeshRequest>) => void) | null;
  postMessage(reply: MeshReply, transfer?: Transferable[]): void;
};

/** Progress messages at most this often: a message a sample block would flood the page. */
const PROGRESS_MS = 50;

scope.onmessage = (e) => {
  const req = e.data;
  if (req.type === 'export') void run(req);
  else if (req.type === 'bounds') scope.postMessage(boundsOf(req.doc, req.time, req.id));
  else
    scope.postMessage({
      type: 'estimate',
      id: req.id,
      triangles: estimateOrNull(() => estimateTriangles(req.doc, req.resolution, req.bounds)),
    });
};

/** The scene's own bound, or why it has none (MeshError's message: an infinite repeat, a lone plane). */
function boundsOf(doc: MeshRequest['doc'], time: number, id: number): MeshReply {
  try {
    return { type: 'bounds', id, box: sceneBounds(doc, time), problem: null };
  } catch (err) {
    return { type: 'bounds', id, box: null, problem: (err as Error).message };
  }
}

function estimateOrNull(estimate: () => number): number | null {
  try {
    return estimate();
  } catch {
    // The export itself reports what is wrong; the estimate just stays blank.
    return null;
  }
}

async function run(req: ExportRequest): Promise<void> {
  let gpu: GpuFieldSampler | null = null;
  try {
    const sampler: SamplerUsed = { kind: 'cpu' };
    if (req.gpu) {
      try {
        gpu = createGpuSampler(req.doc, {}, { time: req.time });
        sampler.kind = 'gpu';
      } catch (err) {
        sampler.fallback = (err as Error).message;
      }
    }
    let last = 0;
    const { mesh, stats } = await meshDocument(req.doc, {
      resolution: req.resolution,
      bounds: req.bounds,
      time: req.time,
      colors: req.colors && req.format !== 'stl',
      ...(gpu ? { sampler: gpu } : {}),
      onProgress: (fraction) => {
        const now = performance.now();
        if (now - last < PROGRESS_MS && fraction < 1) return;
        last = now;
        scope.postMessage({ type: 'progress', fraction });
      },
    });
    const bytes = await writeMesh(mesh, req.format);
    scope.postMessage({ type: 'done', bytes, stats, sampler }, [bytes.buffer]);
  } catch (err) {
    const code = err instanceof MeshError ? err.code : 'internal';
    scope.postMessage({ type: 'error', code, message: (err as Error).message || String(err) });
  } finally {
    gpu?.dispose();
  }
}
