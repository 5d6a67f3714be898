import type { SceneDocument } from '@sdfgraph/graph';
import type { Box, MeshFormat, MeshStats } from '@sdfgraph/mesh';

/** One export for the mesh worker (meshWorker.ts). */
export interface ExportRequest {
  type: 'export';
  doc: SceneDocument;
  format: MeshFormat;
  resolution: number;
  bounds: Box;
  time: number;
  colors: boolean;
  /** Sample the field on the GPU (OffscreenCanvas WebGL2) where the worker can; else on the CPU. */
  gpu: boolean;
}

/**
 * What the editor asks the worker: an export, or the two quick answers the dialog shows (the scene's
 * bounds, a triangle estimate), which take CPU distances that must stay off the page's thread.
 */
export type MeshRequest =
  | ExportRequest
  | { type: 'bounds'; id: number; doc: SceneDocument; time: number }
  | { type: 'estimate'; id: number; doc: SceneDocument; resolution: number; bounds: Box };

/** Which sampler computed the field, and why the GPU was not used when it was asked for. */
export interface SamplerUsed {
  kind: 'gpu' | 'cpu';
  /** Set when the GPU was asked for but was not available (the message of the failure). */
  fallback?: string;
}

/** What the worker answers: export progress (0..1), the file, a failure; or a quick answer by id. */
export type MeshReply =
  | { type: 'progress'; fraction: number }
  | { type: 'done'; bytes: Uint8Array; stats: MeshStats; sampler: SamplerUsed }
  | { type: 'error'; code: string; message: string }
  | { type: 'bounds'; id: number; box: Box | null; problem: string | null }
  | { type: 'estimate'; id: number; triangles: number | null };
