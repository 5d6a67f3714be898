import { describe, expect, it } from 'vitest';
import { cameraFromDocument, cameraRay, DEFAULT_CAMERA, normalizeCamera } from './camera.js';

describe('camera', () => {
  it('defaults to the template camera and reads a document camera', () => {
    expect(cameraFromDocument(undefined)).toEqual(DEFAULT_CAMERA);
    expect(cameraFromDocument({ camera: { eye: [1, 2, 3], target: [0, 0, 0] } })).toEqual({
      ...DEFAULT_CAMERA,
      eye: [1, 2, 3],
      target: [0, 0, 0],
    });
  });
  it('ignores malformed parts and clamps fov', () => {
    const c = normalizeCamera({ eye: [Number.NaN, 0, 0] as never, fov: 500, up: [0, 0, 0] });
    expect(c.eye).toEqual(DEFAULT_CAMERA.eye);
    expect(c.fov).toBe(179);
    expect(c.up).toEqual(DEFAULT_CAMERA.up);
  });
  it('shoots the centre ray at the target', () => {
    const { dir } = cameraRay({ eye: [0, 0, 5], target: [0, 0, 0], up: [0, 1, 0], fov: 45 }, 0.5, 0.5, 1.25);
    expect(dir[2]).toBeCloseTo(-1);
    const top = cameraRay({ eye: [0, 0, 5], target: [0, 0, 0], up: [0, 1, 0], fov: 90 }, 0.5, 0, 1).dir;
    expect(top[1]).toBeCloseTo(Math.SQRT1_2);
  });
});
