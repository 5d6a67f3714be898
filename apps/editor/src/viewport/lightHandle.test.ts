import { describe, expect, it } from 'vitest';
import type { Light } from '@sdfgraph/graph';
import { movePointLight, projectPoint, unprojectPoint } from './lightHandle';

const camera = {
  eye: [0, 2.5, 6] as [number, number, number],
  target: [0, 0.5, 0] as [number, number, number],
  up: [0, 1, 0] as [number, number, number],
  fov: 45,
};

describe('light handles', () => {
  it('project the target to the centre of the viewport and points behind the camera to nothing', () => {
    const p = projectPoint(camera, camera.target, 400, 300)!;
    expect(p.x).toBeCloseTo(200, 9);
    expect(p.y).toBeCloseTo(150, 9);
    expect(p.depth).toBeCloseTo(Math.hypot(2, 6), 9);
    expect(projectPoint(camera, [0, 2.5, 7], 400, 300)).toBeNull();
  });

  it('put a point above the target above the centre, and unproject back to the same point', () => {
    const world: [number, number, number] = [1.2, 2, -0.5];
    const p = projectPoint(camera, world, 400, 300)!;
    expect(p.x).toBeGreaterThan(200);
    const back = unprojectPoint(camera, p.x, p.y, p.depth, 400, 300);
    back.forEach((c, i) => expect(c).toBeCloseTo(world[i], 9));
    const above = projectPoint(camera, [0, 1.5, 0], 400, 300)!;
    expect(above.y).toBeLessThan(150);
  });

  it('move only the dragged point light', () => {
    const lights: Light[] = [
      { type: 'directional', direction: [0, 1, 0], color: [1, 1, 1], intensity: 1, shadows: true, softness: 16 },
      { type: 'point', position: [0, 1, 0], color: [1, 0, 0], intensity: 5, shadows: false, softness: 16 },
    ];
    const moved = movePointLight(lights, 1, [2, 3, 4]);
    expect(moved[1]).toEqual({ ...lights[1], position: [2, 3, 4] });
    expect(moved[0]).toBe(lights[0]);
    expect(movePointLight(lights, 0, [2, 3, 4])[0]).toBe(lights[0]);
  });
});
