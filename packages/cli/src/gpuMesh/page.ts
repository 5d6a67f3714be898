/**
 * Page side of GPU meshing: bundled by scripts/bundleRenderer.mjs into packages/cli/dist/meshPage.js
 * (an IIFE) and loaded into headless Chromium by run.ts, it exposes `sdfMesh(request)`: meshDocument
 * with the field sampled by the renderer's GPU sampler (WebGL2 float targets), then the file written.
 * Written against globalThis so that it type-checks with the CLI's Node libraries.
 */
import { meshDocument, writeMesh, MeshError, type FieldSampler } from '@sdfgraph/mesh';
import { createGpuSampler } from '@sdfgraph/renderer/mesh';
import type { MeshPageReply, MeshPageRequest } from './protocol.js';

async function sdfMesh(req: MeshPageRequest): Promise<MeshPageReply> {
  const t0 = performance.now();
  let gpu: ReturnType<typeof createGpuSampler> | null = null;
  try {
    // 'cpu': the mesher's own CPU field in this page, a baseline measured under the same conditions.
    gpu = req.sampler === 'gpu' ? createGpuSampler(req.doc, {}, { time: req.options.time ?? 0 }) : null;
    const setupMs = performance.now() - t0;
    const sampler: FieldSampler | undefined = gpu ?? undefined;
    const timed = sampler ? timedSampler(sampler) : null;
    const { mesh, stats } = await meshDocument(req.doc, {
      ...req.options,
      ...(timed ? { sampler: timed.sampler } : {}),
    });
    const bytes = req.format ? await writeMesh(mesh, req.format) : null;
    return {
      ok: true,
      stats,
      draws: gpu?.draws ?? 0,
      setupMs,
      sampleMs: timed?.ms.sampleMs ?? null,
      pointsMs: timed?.ms.pointsMs ?? null,
      totalMs: performance.now() - t0,
      bytes: bytes ? base64(bytes) : null,
    };
  } catch (e) {
    return {
      ok: false,
      code: e instanceof MeshError ? e.code : ((e as { code?: string }).code ?? 'internal'),
      message: (e as Error).message,
    };
  } finally {
    gpu?.dispose();
  }
}

/** The sampler with the time spent in each of its two calls added up (for the benchmark's breakdown). */
function timedSampler(inner: FieldSampler) {
  const ms = { sampleMs: 0, pointsMs: 0 };
  const sampler: FieldSampler = {
    async sample(origin, step, n, out) {
      const t = performance.now();
      await inner.sample(origin, step, n, out);
      ms.sampleMs += performance.now() - t;
    },
    async samplePoints(points, out) {
      const t = performance.now();
      await inner.samplePoints!(points, out);
      ms.pointsMs += performance.now() - t;
    },
  };
  return { sampler, ms };
}

function base64(bytes: Uint8Array): string {
  let s = '';
  for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(s);
}

(globalThis as unknown as { sdfMesh: typeof sdfMesh; sdfMeshReady: boolean }).sdfMesh = sdfMesh;
(globalThis as unknown as { sdfMeshReady: boolean }).sdfMeshReady = true;
