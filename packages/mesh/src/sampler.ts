import type { SceneField } from '@sdfgraph/compiler';
import type { FieldSampler } from './types.js';

/** The default sampler: the scene's CPU field (createSceneField), on the calling thread. */
export function cpuSampler(field: SceneField): FieldSampler {
  const distance = field.distance;
  return {
    sample(origin, step, n, out) {
      let i = 0;
      for (let k = 0; k < n[2]; k++) {
        const z = origin[2] + k * step;
        for (let j = 0; j < n[1]; j++) {
          const y = origin[1] + j * step;
          for (let l = 0; l < n[0]; l++) out[i++] = distance(origin[0] + l * step, y, z);
        }
      }
    },
    samplePoints(points, out) {
      for (let i = 0; i < out.length; i++) out[i] = distance(points[3 * i], points[3 * i + 1], points[3 * i + 2]);
    },
  };
}
