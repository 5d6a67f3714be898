import { cameraRay, type CameraState } from '@sdfgraph/renderer';
import { describe, expect, it } from 'vitest';
import { projectBox } from './projectBox';

const camera: CameraState = { eye: [3, 2, 4], target: [0, 0.5, 0], up: [0, 1, 0], fov: 50 };

describe('projectBox', () => {
  it('puts every corner on the pixel whose camera ray passes through it', () => {
    const box = { min: [-1, 0, -0.5] as [number, number, number], max: [0.5, 1.5, 1] as [number, number, number] };
    const [w, h] = [640, 360];
    const segments = projectBox(box, camera, w, h);
    expect(segments).toHaveLength(12);
    for (const s of segments) {
      for (const [x, y] of [
        [s.x1, s.y1],
        [s.x2, s.y2],
      ]) {
        const ray = cameraRay(camera, x / w, y / h, w / h);
        // The ray through the projected pixel passes within 1e-9 of one of the box's corners.
        const corners = [0, 1, 2, 3, 4, 5, 6, 7].map((i) => [
          i & 1 ? box.max[0] : box.min[0],
          i & 2 ? box.max[1] : box.min[1],
          i & 4 ? box.max[2] : box.min[2],
        ]);
        const miss = Math.min(
          ...corners.map((c) => {
            const d = [c[0] - ray.origin[0], c[1] - ray.origin[1], c[2] - ray.origin[2]];
            const t = d[0] * ray.dir[0] + d[1] * ray.dir[1] + d[2] * ray.dir[2];
            return Math.hypot(d[0] - t * ray.dir[0], d[1] - t * ray.dir[1], d[2] - t * ray.dir[2]);
          }),
        );
        expect(miss).toBeLessThan(1e-9);
      }
    }
  });

  it('leaves out edges behind the eye and cuts those through it', () => {
    // The eye sits inside the box: the 4 edges of its far face (z = -3) stay whole, the 4 along z are cut at the near plane.
    const box = { min: [-1, -1, -3] as [number, number, number], max: [1, 1, 6] as [number, number, number] };
    const inside: CameraState = { eye: [0, 0, 5], target: [0, 0, 0], up: [0, 1, 0], fov: 60 };
    const segments = projectBox(box, inside, 100, 100);
    expect(segments).toHaveLength(8);
    for (const s of segments) expect([s.x1, s.y1, s.x2, s.y2].every(Number.isFinite)).toBe(true);
  });
});
