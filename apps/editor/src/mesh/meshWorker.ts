/**
 * The mesh export's worker: meshes the scene (@sdfgraph/mesh) and writes the file off the page's
 * thread, so the editor answers input however long a mesh takes. The field is sampled on the GPU
 * (an OffscreenCanvas WebGL2 context of the worker's own) where that works, else on the CPU; the
 * crossing points and normals always come from the CPU field, in float64 (gpuFieldSampler).
 * Cancel terminates the worker (meshClient.ts), so nothing here waits on a flag.
 */
import { createSceneField } from '@sdfgraph/compiler';
import { cpuSampler, meshDocument, writeMesh, MeshError, type FieldSampler } from '@sdfgraph/mesh';
import { createGpuSampler, type GpuFieldSampler } from '@sdfgraph/renderer/mesh';
import type { MeshReply, MeshRequest, SamplerUsed } from './protocol';

// The editor's tsconfig has the DOM library, not the worker one: the worker scope as used here.
const scope = self as unknown as {
  onmessage: ((e: MessageEvent<MeshRequest>) => void) | null;
  postMessage(reply: MeshReply, transfer?: Transferable[]): void;
};

/** Progress messages at most this often: a message a sample block would flood the page. */
const PROGRESS_MS = 50;

scope.onmessage = (e) => {
  void run(e.data);
};

async function run(req: MeshRequest): Promise<void> {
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
      ...(gpu ? { sampler: gpuFieldSampler(gpu, req) } : {}),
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

/**
 * The grid from the GPU, the scattered points from the CPU field. The mesher takes normals from
 * differences a thousandth of a cell apart, where float32 points (the GPU's) are off by about a
 * percent of the offset at |p| ~ 2; the CPU's float64 keeps box corners sharp (the grid is most of
 * the samples, so most of the time stays on the GPU).
 */
function gpuFieldSampler(gpu: GpuFieldSampler, req: MeshRequest): FieldSampler {
  const field = createSceneField(req.doc, req.time, { objectsOnly: true });
  return { sample: gpu.sample, samplePoints: field.ok ? cpuSampler(field.value).samplePoints : gpu.samplePoints };
}
