import type { SceneDocument } from '@sdfgraph/graph';
import type { MeshFormat, MeshOptions, MeshStats } from '@sdfgraph/mesh';

/** One GPU meshing job for the page (page.ts). */
export interface MeshPageRequest {
  doc: SceneDocument;
  options: Pick<MeshOptions, 'resolution' | 'bounds' | 'time' | 'colors' | 'method'>;
  /** The file to write, or none (the benchmark wants the stats only). */
  format?: MeshFormat;
  /** The GPU sampler, or the mesher's default CPU field (a baseline in the same page). */
  sampler: 'gpu' | 'cpu';
}

/** The page's answer: stats, draws and times (sampler calls: GPU only), the file as base64; or the failure's code and message. */
export type MeshPageReply =
  | {
      ok: true;
      stats: MeshStats;
      draws: number;
      setupMs: number;
      sampleMs: number | null;
      pointsMs: number | null;
      totalMs: number;
      bytes: string | null;
    }
  | { ok: false; code: string; message: string };
