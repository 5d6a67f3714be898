import { describe, expect, it } from 'vitest';
import { orbitByKey } from './keyboardOrbit';

const view = {
  eye: [0, 0, 5] as [number, number, number],
  target: [0, 0, 0] as [number, number, number],
  up: [0, 1, 0] as [number, number, number],
  fov: 45,
};
const dist = (v: { eye: number[]; target: number[] }) => Math.hypot(...v.eye.map((e, i) => e - v.target[i]));

describe('keyboard orbit', () => {
  it('orbits at a constant distance and zooms with + and -', () => {
    const left = orbitByKey(view, 'ArrowLeft')!;
    expect(dist(left)).toBeCloseTo(5);
    expect(left.eye[0]).not.toBeCloseTo(0);
    const up = orbitByKey(view, 'ArrowUp')!;
    expect(dist(up)).toBeCloseTo(5);
    expect(up.eye[1]).toBeGreaterThan(0);
    expect(dist(orbitByKey(view, '+')!)).toBeCloseTo(4.5);
    expect(dist(orbitByKey(view, '-')!)).toBeCloseTo(5 / 0.9);
    expect(orbitByKey(view, 'x')).toBeNull();
  });
  it('stops before the pole', () => {
    let v = view;
    for (let i = 0; i < 40; i++) v = orbitByKey(v, 'ArrowUp') ?? v;
    expect(v.eye[1] / dist(v)).toBeLessThan(0.9951);
  });
});

describe('keyboard turntable', () => {
  const floor = { normal: [0, 1, 0] as [number, number, number], offset: -0.8 };
  it('keeps world up and a level horizon, and stops above the ground', () => {
    const rolled = { ...view, up: [0.2, 0.98, 0] as [number, number, number] };
    const left = orbitByKey(rolled, 'ArrowLeft', 'turntable', floor)!;
    expect(left.up).toEqual([0, 1, 0]);
    expect(left.eye[1]).toBeCloseTo(0, 10);
    expect(dist(left)).toBeCloseTo(5, 10);
    let v = view;
    for (let i = 0; i < 40; i++) v = orbitByKey(v, 'ArrowDown', 'turntable', floor) ?? v;
    // The margin above the ground at y = -0.8: 2 % of the distance, 5.
    expect(v.eye[1]).toBeCloseTo(-0.8 + 0.1, 10);
    expect(orbitByKey(view, 'x', 'turntable', floor)).toBeNull();
  });
});
