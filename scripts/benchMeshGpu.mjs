// GPU path of mesh export, timed: meshDocument with the renderer's GPU field sampler in headless
// Chromium (SwiftShader here: a CPU rasterizer, so these are CPU numbers too), for presets at a
// resolution; --sampler cpu runs the mesher's default CPU field in the same page, as a baseline.
// Usage: node scripts/benchMeshGpu.mjs [--resolution 256] [--presets csg-showcase,paper-menger] [--sampler gpu|cpu] [--rounds 2]
// Needs `npm run build` (packages/cli/dist/gpuMesh/run.js, packages/cli/dist/meshPage.js).
import { getPreset } from '@sdfgraph/presets';
import { launchGpuMesher } from '../packages/cli/dist/gpuMesh/run.js';

const arg = (name, fallback) => {
  const i = process.argv.indexOf(`--${name}`);
  return i > 0 ? process.argv[i + 1] : fallback;
};
const resolution = Number(arg('resolution', '256'));
const presets = arg('presets', 'csg-showcase,paper-menger').split(',');
const sampler = arg('sampler', 'gpu');
const rounds = Number(arg('rounds', '1'));

const mesher = await launchGpuMesher();
try {
  for (const id of presets) {
    const doc = getPreset(id)?.document;
    if (!doc) throw new Error(`no preset ${id}`);
    for (let r = 0; r < rounds; r++) {
      const t0 = performance.now();
      const res = await mesher.mesh({ doc, options: { resolution, colors: true }, sampler });
      const wall = performance.now() - t0;
      if (!res.ok) throw new Error(`${id}: ${res.code}: ${res.message}`);
      const s = res.stats;
      console.log(
        JSON.stringify({
          preset: id,
          resolution,
          sampler,
          round: r,
          seconds: +s.seconds.toFixed(3),
          setupMs: Math.round(res.setupMs),
          sampleMs: res.sampleMs === null ? null : Math.round(res.sampleMs),
          pointsMs: res.pointsMs === null ? null : Math.round(res.pointsMs),
          pageMs: Math.round(res.totalMs),
          wallMs: Math.round(wall),
          triangles: s.triangles,
          vertices: s.vertices,
          closed: s.closed,
          cellsSampled: s.cellsSampled,
          draws: res.draws,
        }),
      );
    }
  }
} finally {
  await mesher.close();
}
