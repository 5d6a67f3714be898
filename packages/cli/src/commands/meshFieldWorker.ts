import { parentPort, workerData } from 'node:worker_threads';
import { createSceneField } from '@sdfgraph/compiler';

/**
 * A worker of threadedSampler: the scene's objects field (the same closures meshDocument builds on
 * the main thread, so the same distances to the bit), answering batches of points with distances.
 */
const { doc, time } = workerData as { doc: unknown; time: number };
const field = createSceneField(doc, time, { objectsOnly: true });
parentPort!.on('message', ({ id, points }: { id: number; points: Float64Array }) => {
  if (!field.ok) {
    parentPort!.postMessage({ id, error: 'the scene does not compile' });
    return;
  }
  const distance = field.value.distance;
  const out = new Float64Array(points.length / 3);
  for (let i = 0; i < out.length; i++) out[i] = distance(points[3 * i], points[3 * i + 1], points[3 * i + 2]);
  parentPort!.postMessage({ id, out }, [out.buffer]);
});
