import type { SceneDocument } from '@sdfgraph/graph';
import type { MeshFormat, MeshOptions, MeshStats } from '@sdfgraph/mesh';

/** One GPU meshing job for the page (page.ts). */
export interface MeshPageRequest {
  doc: SceneDocument;
  options: Pick<MeshOptions, 'resolution' | 'bounds' | 'time' | 'colors' | 'method'>;
  /** The file to write, or none (the benchmark wants the stats only). */
  format?: MeshFormat;
  /** Where crossing points and normals come from: the GPU (float32) or the CPU field (float64). */
  points: 'gpu' | 'cpu';
}

/** The page's answer: stats, draws and times, the file as base64; or the failure's code and message. */
export type MeshPageReply =
  | { ok: true; stats: MeshStats; draws: number; setupMs: number; sampleMs: number; pointsMs: number; totalMs: number; bytes: string | null }
  | { ok: false; code: string; message: string };
