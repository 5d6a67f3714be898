import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import type { Vec3 } from '@sdfgraph/graph';
import { cameraBasis, type CameraState } from './camera.js';
import {
  dollyTurntable,
  groundMargin,
  heightAbove,
  keepAboveGround,
  MAX_PITCH,
  orbitTurntable,
  panTurntable,
} from './turntable.js';

const start: CameraState = { eye: [3.2, 2.2, 4.2], target: [0.3, 0, 0], up: [0, 1, 0], fov: 45 };
const floor = { normal: [0, 1, 0] as Vec3, offset: -0.8 };
const dist = (c: CameraState) => Math.hypot(c.eye[0] - c.target[0], c.eye[1] - c.target[1], c.eye[2] - c.target[2]);

/** A drag: orbit (yaw, pitch in radians), dolly (factor) or pan (pixels). */
const move = fc.oneof(
  fc.record({
    k: fc.constant('orbit' as const),
    a: fc.double({ min: -4, max: 4, noNaN: true }),
    b: fc.double({ min: -4, max: 4, noNaN: true }),
  }),
  fc.record({ k: fc.constant('dolly' as const), a: fc.double({ min: 0.2, max: 5, noNaN: true }), b: fc.constant(0) }),
  fc.record({
    k: fc.constant('pan' as const),
    a: fc.double({ min: -400, max: 400, noNaN: true }),
    b: fc.double({ min: -400, max: 400, noNaN: true }),
  }),
);
const apply = (
  c: CameraState,
  m: fc.RecordValue<{ k: string; a: number; b: number }>,
  g: typeof floor | null,
): CameraState =>
  m.k === 'orbit'
    ? orbitTurntable(c, m.a, m.b, g)
    : m.k === 'dolly'
      ? dollyTurntable(c, m.a, g)
      : panTurntable(c, m.a, m.b, 600, g);

describe('turntable', () => {
  it('a sideways orbit turns about world Y at the same distance and height, with a level horizon', () => {
    const c = orbitTurntable(start, 0.3, 0);
    expect(dist(c)).toBeCloseTo(dist(start), 10);
    expect(c.eye[1]).toBeCloseTo(start.eye[1], 10);
    expect(c.up).toEqual([0, 1, 0]);
    // Level horizon: the image's right axis has no vertical part.
    expect(cameraBasis(c).right[1]).toBeCloseTo(0, 12);
    // 0.3 rad about Y: the eye's offset from the target turned by 0.3 rad in the XZ plane.
    const before = Math.atan2(start.eye[0] - start.target[0], start.eye[2] - start.target[2]);
    const after = Math.atan2(c.eye[0] - c.target[0], c.eye[2] - c.target[2]);
    expect(after - before).toBeCloseTo(0.3, 10);
  });

  it('levels a rolled saved view on the first drag, and leaves it as it is until then', () => {
    const rolled: CameraState = { ...start, up: [0.3, 0.95, 0] };
    expect(orbitTurntable(rolled, 0.01, 0).up).toEqual([0, 1, 0]);
  });

  it('pitch stops short of the poles', () => {
    const top = orbitTurntable(start, 0, 10);
    expect(Math.asin((top.eye[1] - top.target[1]) / dist(top))).toBeCloseTo(MAX_PITCH, 10);
    const bottom = orbitTurntable(start, 0, -10);
    expect(Math.asin((bottom.eye[1] - bottom.target[1]) / dist(bottom))).toBeCloseTo(-MAX_PITCH, 10);
  });

  it('up stays world up and the horizon level after arbitrary drags', () => {
    fc.assert(
      fc.property(fc.array(move, { minLength: 1, maxLength: 30 }), (moves) => {
        let c = start;
        for (const m of moves) c = apply(c, m, null);
        expect(c.up).toEqual([0, 1, 0]);
        const { right, up } = cameraBasis(c);
        expect(Math.abs(right[1])).toBeLessThan(1e-9);
        // Never upside down: the image's up has a positive world-up part.
        expect(up[1]).toBeGreaterThan(Math.cos(MAX_PITCH) - 1e-9);
      }),
      { numRuns: 300 },
    );
  });

  it('the eye stays the margin above the ground plane after arbitrary drags', () => {
    fc.assert(
      fc.property(fc.array(move, { minLength: 1, maxLength: 30 }), (moves) => {
        let c = start;
        for (const m of moves) {
          c = apply(c, m, floor);
          expect(c.eye[1]).toBeGreaterThanOrEqual(floor.offset + groundMargin(dist(c)) - 1e-9);
        }
      }),
      { numRuns: 300 },
    );
  });

  it('a downward orbit stops at the ground, keeping its distance', () => {
    const c = orbitTurntable(start, 0, -3, floor);
    expect(c.eye[1]).toBeCloseTo(floor.offset + groundMargin(dist(start)), 10);
    expect(dist(c)).toBeCloseTo(dist(start), 10);
  });

  it('a tilted ground is kept below the eye along its normal', () => {
    const n = [0.6, 0.8, 0] as Vec3;
    const tilted = { normal: n, offset: 0.5 };
    const c = orbitTurntable(start, 2, -1.5, tilted);
    expect(heightAbove(c.eye, tilted)).toBeGreaterThanOrEqual(groundMargin(dist(c)) - 1e-9);
  });

  it('keepAboveGround lifts only an eye below the margin', () => {
    const low: CameraState = { ...start, eye: [0, -2, 5] };
    expect(keepAboveGround(low, floor).eye[1]).toBeCloseTo(-0.8 + groundMargin(dist(keepAboveGround(low, floor))), 1);
    expect(keepAboveGround(start, floor)).toBe(start);
    expect(keepAboveGround(low, null)).toBe(low);
  });

  it('pans eye and target together by the distance a pixel spans at the target', () => {
    const c = panTurntable({ eye: [0, 0, 5], target: [0, 0, 0], up: [0, 1, 0], fov: 90 }, 100, 0, 1000);
    // 2 * 5 * tan(45 deg) / 1000 = 0.01 per pixel; dragging right moves the view left.
    expect(c.target[0]).toBeCloseTo(-1, 10);
    expect(c.eye[0]).toBeCloseTo(-1, 10);
    expect(c.eye[2]).toBeCloseTo(5, 10);
  });

  it('dolly scales the distance and never passes the target', () => {
    expect(dist(dollyTurntable(start, 0.5))).toBeCloseTo(dist(start) / 2, 10);
    expect(dist(dollyTurntable(start, 0))).toBeCloseTo(dist(start), 10);
    expect(dist(dollyTurntable(start, 1e-9))).toBeGreaterThan(0);
  });
});
