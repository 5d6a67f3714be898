import { ground, SceneBuilder } from '../builder.js';

/** The paper's Menger sponge over a ground plane (Figure 1, first image), viewed ~45 degrees above horizontal. */
export function mengerSponge() {
  const b = new SceneBuilder('Menger sponge');
  const sponge = b.node('fractal.menger', { iterations: 4, size: 1 });
  const lifted = b.wrap('domain.translate', { offset: [0, 1, 0] }, sponge);
  const painted = b.wrap('mat.material', { color: [0.85, 0.78, 0.62], reflectivity: 0 }, lifted);
  return b.build(b.union(ground(b), painted), { eye: [2.9, 3.6, 3.7], target: [0, 0.8, 0], fov: 45 });
}

/** The paper's U-shape (Figure 1, third image): a tube bent into a U, standing on the ground. */
export function uShape() {
  const b = new SceneBuilder('U-shape');
  const u = b.node('fractal.uShape', { width: 1.2, height: 1.1, radius: 0.22 });
  // The bend's lowest point is width / 2 + radius below the origin: stand it on the ground.
  const lifted = b.wrap('domain.translate', { offset: [0, 0.84, 0] }, u);
  const painted = b.wrap('mat.material', { color: [0.25, 0.55, 0.85], reflectivity: 0.3 }, lifted);
  return b.build(b.union(ground(b), painted), { eye: [2.8, 2.9, 3.6], target: [0, 0.9, 0], fov: 45 });
}

/**
 * The paper's knot with a displacement function (Figure 1, fourth image). The paper notes the knot is
 * "already animated by default": here Time drives its rotation about y.
 */
export function torusKnot() {
  const b = new SceneBuilder('Knot with displacement');
  const knot = b.node('fractal.torusKnot', {
    p: 2,
    q: 3,
    majorRadius: 1,
    minorRadius: 0.4,
    tubeRadius: 0.18,
    amplitude: 0.04,
    frequency: 12,
  });
  const spin = b.node('domain.rotate', { axis: [0, 1, 0], angle: 0 }, 'Spin');
  b.connect(knot, spin, 'shape');
  const time = b.node('value.time', { speed: 1 });
  const degrees = b.node('value.multiply', { a: 1, b: 30 }, 'Degrees per second');
  b.connect(time, degrees, 'a');
  b.connect(degrees, spin, 'angle');
  const upright = b.wrap('domain.rotateEuler', { angles: [90, 0, 0] }, spin);
  const lifted = b.wrap('domain.translate', { offset: [0, 1.75, 0] }, upright);
  const painted = b.wrap('mat.material', { color: [0.9, 0.35, 0.2], reflectivity: 0.2 }, lifted);
  return b.build(b.union(ground(b), painted), { eye: [3, 3.3, 3.9], target: [0, 1.4, 0], fov: 45 });
}
