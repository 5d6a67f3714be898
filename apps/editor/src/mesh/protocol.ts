import type { SceneDocument } from '@sdfgraph/graph';
import type { Box, MeshFormat, MeshStats } from '@sdfgraph/mesh';

/** What the editor asks the mesh worker (meshWorker.ts) to do: one export. */
export interface MeshRequest {
  type: 'mesh';
  doc: SceneDocument;
  format: MeshFormat;
  resolution: number;
  bounds: Box;
  time: number;
  colors: boolean;
  /** Sample the field on the GPU (OffscreenCanvas WebGL2) where the worker can; else on the CPU. */
  gpu: boolean;
}

/** Which sampler computed the field, and why the GPU was not used when it was asked for. */
export interface SamplerUsed {
  kind: 'gpu' | 'cpu';
  /** Set when the GPU was asked for but was not available (the message of the failure). */
  fallback?: string;
}

/** What the worker answers: progress (0..1), the file, or a failure the dialog shows. */
export type MeshReply =
  | { type: 'progress'; fraction: number }
  | { type: 'done'; bytes: Uint8Array; stats: MeshStats; sampler: SamplerUsed }
  | { type: 'error'; code: string; message: string };
