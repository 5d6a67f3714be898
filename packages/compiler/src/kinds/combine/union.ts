import { clamp, step } from '../../math/glslMath.js';
import { combine, type KindDef } from '../types.js';
import { enclose, grow } from '../../math/bounds.js';
import { blendRamp, blendRampGlsl, fOpUnionChamfer, fOpUnionRound, opSmoothUnion } from './ops.js';
import { CHAMFER_PARAM, HG_SDF_SOURCE, K_PARAM, ROUND_PARAM, SMIN_SOURCE, SQRT2_LIPSCHITZ } from './params.js';

export const union = combine({
  id: 'op.union',
  title: 'Union',
  category: 'combine',
  doc: 'Both shapes together (hard minimum).',
  source: 'Quilez, "Distance functions" (iquilezles.org/articles/distfunctions)',
  params: [],
  lib: [],
  exact: false,
  lipschitz: () => 1,
  glsl: (da, db) => `min(${da}, ${db})`,
  cpu: (da, db) => Math.min(da, db),
  blend: { glsl: (da, db) => `step(${db}, ${da})`, cpu: (da, db) => step(db, da) },
  bounds: (ba, bb) => enclose(ba, bb),
  hardUnion: true,
});

export const smoothUnion = combine({
  id: 'op.smoothUnion',
  title: 'Smooth Union',
  category: 'combine',
  doc: 'Both shapes blended together over a distance k.',
  source: SMIN_SOURCE,
  params: [K_PARAM],
  lib: ['opSmoothUnion'],
  exact: false,
  // grad = h grad a + (1 - h) grad b for the quadratic smin, so it never exceeds the children's.
  lipschitz: () => 1,
  glsl: (da, db, a) => `opSmoothUnion(${da}, ${db}, ${a.k})`,
  cpu: (da, db, a) => opSmoothUnion(da, db, a.k),
  // weight of b = 1 - h
  blend: {
    glsl: (da, db, a) => `(1.0 - clamp(0.5 + 0.5 * (${db} - ${da}) / max(${a.k}, 1e-6), 0.0, 1.0))`,
    cpu: (da, db, a) => 1 - clamp(0.5 + (0.5 * (db - da)) / Math.max(a.k, 1e-6), 0, 1),
  },
  // smin >= min - k/4 (at h = 1/2), so the surface lies within k/4 of one of the shapes.
  bounds: (ba, bb, a) => grow(enclose(ba, bb), a.k / 4),
});

export const chamferUnion = combine({
  id: 'op.chamferUnion',
  title: 'Chamfer Union',
  category: 'combine',
  doc: 'Both shapes together with a 45-degree bevel of size k where they meet.',
  source: `${HG_SDF_SOURCE}, fOpUnionChamfer`,
  params: [CHAMFER_PARAM],
  lib: ['fOpUnionChamfer'],
  exact: false,
  lipschitz: SQRT2_LIPSCHITZ,
  glsl: (da, db, a) => `fOpUnionChamfer(${da}, ${db}, ${a.k})`,
  cpu: (da, db, a) => fOpUnionChamfer(da, db, a.k),
  blend: { glsl: (da, db, a) => blendRampGlsl(`${da} - ${db}`, a.k), cpu: (da, db, a) => blendRamp(da - db, a.k) },
  // The bevel is where a + b <= k outside both, so min(a, b) <= k/2 there.
  bounds: (ba, bb, a) => grow(enclose(ba, bb), a.k / 2),
});

export const roundUnion = combine({
  id: 'op.roundUnion',
  title: 'Round Union',
  category: 'combine',
  doc: 'Both shapes together with a quarter-circle fillet of radius r where they meet.',
  source: `${HG_SDF_SOURCE}, fOpUnionRound`,
  params: [ROUND_PARAM],
  lib: ['fOpUnionRound'],
  exact: false,
  lipschitz: SQRT2_LIPSCHITZ,
  glsl: (da, db, a) => `fOpUnionRound(${da}, ${db}, ${a.r})`,
  cpu: (da, db, a) => fOpUnionRound(da, db, a.r),
  blend: { glsl: (da, db, a) => blendRampGlsl(`${da} - ${db}`, a.r), cpu: (da, db, a) => blendRamp(da - db, a.r) },
  // The fillet is where (r - a)^2 + (r - b)^2 >= r^2 with a, b in [0, r]: min(a, b) <= r (1 - sqrt(1/2)).
  bounds: (ba, bb, a) => grow(enclose(ba, bb), a.r * (1 - Math.SQRT1_2)),
});

/** The n-ary union; the compiler emits it with bounding-volume culling. */
export const unionN: KindDef = {
  role: 'union',
  id: 'op.unionN',
  title: 'Union (many)',
  category: 'combine',
  doc: 'Any number of shapes together; children far from the point are skipped using their bounds.',
  source:
    'Hard union: Quilez, "Distance functions"; culling: bounding-volume hierarchy (spheres around costly children, rounded boxes around groups)',
  params: [],
  lib: [],
};
