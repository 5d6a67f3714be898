import { ground, SceneBuilder } from '../builder.js';

/** Smooth blends, chamfers, round fillets, limited repetition and a twist, side by side. */
export function csgShowcase() {
  const b = new SceneBuilder('CSG showcase');
  // Left: a sphere smooth-unioned with a box.
  const s1 = b.node('sdf.sphere', { radius: 0.6 });
  const b1 = b.node('sdf.box', { size: [0.45, 0.45, 0.45] });
  const blob = b.combine(
    'op.smoothUnion',
    { k: 0.35 },
    b.wrap(
      'mat.material',
      { color: [0.9, 0.3, 0.25], reflectivity: 0 },
      b.wrap('domain.translate', { offset: [0, 0.35, 0] }, s1),
    ),
    b.wrap(
      'mat.material',
      { color: [0.95, 0.8, 0.3], reflectivity: 0 },
      b.wrap('domain.translate', { offset: [0.3, -0.15, 0] }, b1),
    ),
  );
  const left = b.wrap('domain.translate', { offset: [-2.4, 0.75, 0] }, blob);
  // Centre: a box with a chamfered hole and a filleted cylinder.
  const b2 = b.node('sdf.box', { size: [0.6, 0.6, 0.6] });
  const s2 = b.node('sdf.sphere', { radius: 0.78 });
  const carved = b.combine('op.chamferSubtraction', { k: 0.08 }, b2, s2);
  const cyl = b.node('sdf.cappedCylinder', {});
  const joined = b.combine(
    'op.roundUnion',
    { r: 0.12 },
    carved,
    b.wrap('domain.translate', { offset: [0, -0.6, 0] }, cyl),
  );
  const centre = b.wrap(
    'domain.translate',
    { offset: [0, 0.8, 0] },
    b.wrap('mat.material', { color: [0.3, 0.6, 0.9], reflectivity: 0.25 }, joined),
  );
  // Right: a twisted bar repeated three times.
  const bar = b.node('sdf.box', { size: [0.16, 0.7, 0.16] });
  const twisted = b.wrap('domain.twist', { k: 2.2 }, bar);
  const row = b.wrap('domain.repeatLimited', { period: [0.55, 0, 0], count: [1, 0, 0] }, twisted);
  const right = b.wrap(
    'domain.translate',
    { offset: [2.4, 0.7, 0] },
    b.wrap('mat.material', { color: [0.35, 0.8, 0.45], reflectivity: 0 }, row),
  );
  return b.build(b.union(ground(b), left, centre, right), { eye: [0, 3.6, 6.4], target: [0, 0.6, 0], fov: 50 });
}
