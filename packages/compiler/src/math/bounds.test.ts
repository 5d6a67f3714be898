import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { Vec3 } from '@sdfgraph/graph';
import { enclose, encloseAll, roundedBoxAround } from './bounds.js';
import { add, boxDistance, length, normalize, scale, sub } from './glslMath.js';
import type { Sphere } from '../kinds/types.js';

const vec3 = fc.tuple(
  fc.double({ min: -5, max: 5, noNaN: true }),
  fc.double({ min: -5, max: 5, noNaN: true }),
  fc.double({ min: -5, max: 5, noNaN: true }),
);
const sphere = fc.record({ center: vec3, radius: fc.double({ min: 0, max: 2, noNaN: true }) });
const direction = vec3.filter((v) => length(v) > 1e-3).map((v) => normalize(v));

/** The point of sphere `s` farthest along unit `dir`. */
const surface = (s: Sphere, dir: Vec3): Vec3 => add(s.center, scale(dir, s.radius));

describe('encloseAll', () => {
  it('encloses every sphere', () => {
    fc.assert(
      fc.property(fc.array(sphere, { minLength: 1, maxLength: 12 }), (spheres) => {
        const b = encloseAll(spheres)!;
        for (const s of spheres)
          expect(length(sub(s.center, b.center)) + s.radius).toBeLessThanOrEqual(b.radius * (1 + 1e-12) + 1e-12);
      }),
    );
  });

  it('is within 2% of the smallest sphere around a grid of equal spheres, where merging pairwise is not', () => {
    // 16 spheres of radius 0.3 on a 4 x 4 grid of pitch 1: the smallest enclosing sphere has radius
    // 1.5 sqrt(2) + 0.3 (about the centre, to the corners).
    const grid: Sphere[] = [];
    for (let x = 0; x < 4; x++) for (let z = 0; z < 4; z++) grid.push({ center: [x, 0, z], radius: 0.3 });
    const smallest = 1.5 * Math.SQRT2 + 0.3;
    const pairwise = grid.slice(1).reduce<Sphere>((acc, s) => enclose(acc, s)!, grid[0]);
    expect(pairwise.radius).toBeGreaterThan(1.05 * smallest);
    expect(encloseAll(grid)!.radius).toBeLessThan(1.02 * smallest);
  });

  it('is unbounded if any sphere is', () => {
    expect(encloseAll([{ center: [0, 0, 0], radius: 1 }, null])).toBeNull();
  });
});

describe('roundedBoxAround', () => {
  it('holds every point of every sphere', () => {
    fc.assert(
      fc.property(fc.array(sphere, { minLength: 1, maxLength: 8 }), direction, (spheres, dir) => {
        const b = roundedBoxAround(spheres);
        for (const s of spheres)
          expect(boxDistance(sub(surface(s, dir), b.center), b.half) - b.radius).toBeLessThanOrEqual(1e-9);
      }),
    );
  });

  it('is the sphere itself for one sphere, and hugs a flat grid far closer than a sphere', () => {
    const one = roundedBoxAround([{ center: [1, 2, 3], radius: 0.5 }]);
    expect(one).toEqual({ center: [1, 2, 3], half: [0, 0, 0], radius: 0.5 });
    const grid: Sphere[] = [];
    for (let x = 0; x < 4; x++) for (let z = 0; z < 4; z++) grid.push({ center: [x, 0, z], radius: 0.3 });
    const box = roundedBoxAround(grid);
    expect(box.half).toEqual([1.5, 0, 1.5]);
    expect(box.radius).toBeCloseTo(0.3, 12);
    // Straight above the grid's middle at height 1: 0.7 from the box, 1.5 sqrt(2) + 0.3 - 1 inside the sphere.
    const above: Vec3 = [1.5, 1, 1.5];
    expect(boxDistance(sub(above, box.center), box.half) - box.radius).toBeCloseTo(0.7, 12);
    const ball = encloseAll(grid)!;
    expect(length(sub(above, ball.center)) - ball.radius).toBeLessThan(0);
  });
});
