import { createEvaluator, type SceneEvaluator } from '@sdfgraph/compiler';
import type { SceneDocument, Vec3 } from '@sdfgraph/graph';
import { cameraBasis, cameraRay, type CameraState } from './camera.js';

/** What is under a point of the image. */
export interface PickResult {
  /** Distance along the ray. */
  t: number;
  /** Distance along the view axis (what focusDistance measures). */
  depth: number;
  point: Vec3;
  /** The primitive node hit, when the CPU evaluator knows it. */
  nodeId: string | null;
}

/**
 * CPU picking with the compiler's evaluator (the same maths as the GLSL), so no GPU read-back is
 * needed. The evaluator is rebuilt when the document or the time changes.
 */
export class Picker {
  private doc: SceneDocument | null = null;
  private time = NaN;
  private evaluator: SceneEvaluator | null = null;

  pick(
    doc: SceneDocument | null,
    time: number,
    camera: CameraState,
    x: number,
    y: number,
    aspect: number,
    limits: { maxSteps: number; maxDistance: number; epsilon: number },
  ): PickResult | null {
    if (!doc) return null;
    if (doc !== this.doc || time !== this.time) {
      const ev = createEvaluator(doc, time);
      this.evaluator = ev.ok ? ev.value : null;
      this.doc = doc;
      this.time = time;
    }
    if (!this.evaluator) return null;
    const { origin, dir } = cameraRay(camera, x, y, aspect);
    const hit = this.evaluator.raycast(origin, dir, {
      maxSteps: Math.max(256, limits.maxSteps * 2),
      maxDistance: limits.maxDistance,
      epsilon: Math.max(limits.epsilon, 1e-5),
    });
    if (!hit) return null;
    const point: Vec3 = [origin[0] + dir[0] * hit.t, origin[1] + dir[1] * hit.t, origin[2] + dir[2] * hit.t];
    const { fw } = cameraBasis(camera);
    const depth = (point[0] - origin[0]) * fw[0] + (point[1] - origin[1]) * fw[1] + (point[2] - origin[2]) * fw[2];
    return { t: hit.t, depth, point, nodeId: hit.node };
  }
}
