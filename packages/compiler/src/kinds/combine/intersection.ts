import { step } from '../../math/glslMath.js';
import { combine } from '../types.js';
import { smaller } from '../../math/bounds.js';
import { blendRamp, blendRampGlsl, fOpIntersectionChamfer, fOpIntersectionRound, opSmoothIntersection } from './ops.js';
import { CHAMFER_PARAM, HG_SDF_SOURCE, K_PARAM, ROUND_PARAM, SMIN_SOURCE, SQRT2_LIPSCHITZ } from './params.js';

/*
 * Every intersection variant is >= max(a, b), so its shape lies inside both children: the smaller bound
 * encloses it. b's material weight follows b where b is the larger (active) term.
 */

export const intersection = combine({
  id: 'op.intersection',
  title: 'Intersection',
  category: 'combine',
  doc: 'Only where both shapes overlap (hard maximum).',
  source: 'Quilez, "Distance functions" (iquilezles.org/articles/distfunctions)',
  params: [],
  lib: [],
  exact: false,
  lipschitz: () => 1,
  glsl: (da, db) => `max(${da}, ${db})`,
  cpu: (da, db) => Math.max(da, db),
  blend: { glsl: (da, db) => `step(${da}, ${db})`, cpu: (da, db) => step(da, db) },
  bounds: (ba, bb) => smaller(ba, bb),
});

export const smoothIntersection = combine({
  id: 'op.smoothIntersection',
  title: 'Smooth Intersection',
  category: 'combine',
  doc: 'The overlap of both shapes with its edges rounded over a distance k.',
  source: SMIN_SOURCE,
  params: [K_PARAM],
  lib: ['opSmoothIntersection'],
  exact: false,
  lipschitz: () => 1,
  glsl: (da, db, a) => `opSmoothIntersection(${da}, ${db}, ${a.k})`,
  cpu: (da, db, a) => opSmoothIntersection(da, db, a.k),
  // 1 - h of the smin behind it: exactly the ramp over db - da.
  blend: { glsl: (da, db, a) => blendRampGlsl(`${db} - ${da}`, a.k), cpu: (da, db, a) => blendRamp(db - da, a.k) },
  bounds: (ba, bb) => smaller(ba, bb),
});

export const chamferIntersection = combine({
  id: 'op.chamferIntersection',
  title: 'Chamfer Intersection',
  category: 'combine',
  doc: 'The overlap of both shapes with a 45-degree bevel of size k along its edges.',
  source: `${HG_SDF_SOURCE}, fOpIntersectionChamfer`,
  params: [CHAMFER_PARAM],
  lib: ['fOpIntersectionChamfer'],
  exact: false,
  lipschitz: SQRT2_LIPSCHITZ,
  glsl: (da, db, a) => `fOpIntersectionChamfer(${da}, ${db}, ${a.k})`,
  cpu: (da, db, a) => fOpIntersectionChamfer(da, db, a.k),
  blend: { glsl: (da, db, a) => blendRampGlsl(`${db} - ${da}`, a.k), cpu: (da, db, a) => blendRamp(db - da, a.k) },
  bounds: (ba, bb) => smaller(ba, bb),
});

export const roundIntersection = combine({
  id: 'op.roundIntersection',
  title: 'Round Intersection',
  category: 'combine',
  doc: 'The overlap of both shapes with its edges rounded to radius r.',
  source: `${HG_SDF_SOURCE}, fOpIntersectionRound`,
  params: [ROUND_PARAM],
  lib: ['fOpIntersectionRound'],
  exact: false,
  lipschitz: SQRT2_LIPSCHITZ,
  glsl: (da, db, a) => `fOpIntersectionRound(${da}, ${db}, ${a.r})`,
  cpu: (da, db, a) => fOpIntersectionRound(da, db, a.r),
  blend: { glsl: (da, db, a) => blendRampGlsl(`${db} - ${da}`, a.r), cpu: (da, db, a) => blendRamp(db - da, a.r) },
  bounds: (ba, bb) => smaller(ba, bb),
});
