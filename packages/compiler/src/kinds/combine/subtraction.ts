import { step } from '../../math/glslMath.js';
import { combine } from '../types.js';
import { blendRamp, blendRampGlsl, fOpDifferenceChamfer, fOpDifferenceRound, opSmoothSubtraction } from './ops.js';
import { CHAMFER_PARAM, HG_SDF_SOURCE, K_PARAM, ROUND_PARAM, SMIN_SOURCE, SQRT2_LIPSCHITZ } from './params.js';

/*
 * a minus b. Every variant is >= max(a, -b) >= a, so the shape lies inside a: a's bound encloses it.
 * The carved face is b's surface and takes b's material (b's weight is 1 where -b is the active term),
 * so a cutter can colour the cut; give b a's material to hide it.
 */

export const subtraction = combine({
  id: 'op.subtraction',
  title: 'Subtraction',
  category: 'combine',
  doc: 'Shape a with shape b cut out of it.',
  source: 'Quilez, "Distance functions" (iquilezles.org/articles/distfunctions), with a and b in reading order',
  params: [],
  lib: [],
  exact: false,
  lipschitz: () => 1,
  glsl: (da, db) => `max(${da}, -(${db}))`,
  cpu: (da, db) => Math.max(da, -db),
  blend: { glsl: (da, db) => `step(${da}, -(${db}))`, cpu: (da, db) => step(da, -db) },
  bounds: (ba) => ba,
});

export const smoothSubtraction = combine({
  id: 'op.smoothSubtraction',
  title: 'Smooth Subtraction',
  category: 'combine',
  doc: 'Shape a with shape b cut out of it, the cut edges rounded over a distance k.',
  source: SMIN_SOURCE,
  params: [K_PARAM],
  lib: ['opSmoothSubtraction'],
  exact: false,
  lipschitz: () => 1,
  glsl: (da, db, a) => `opSmoothSubtraction(${da}, ${db}, ${a.k})`,
  cpu: (da, db, a) => opSmoothSubtraction(da, db, a.k),
  blend: { glsl: (da, db, a) => blendRampGlsl(`-(${db}) - ${da}`, a.k), cpu: (da, db, a) => blendRamp(-db - da, a.k) },
  bounds: (ba) => ba,
});

export const chamferSubtraction = combine({
  id: 'op.chamferSubtraction',
  title: 'Chamfer Subtraction',
  category: 'combine',
  doc: 'Shape a with shape b cut out of it, the cut edges bevelled at 45 degrees over size k.',
  source: `${HG_SDF_SOURCE}, fOpDifferenceChamfer`,
  params: [CHAMFER_PARAM],
  lib: ['fOpDifferenceChamfer'],
  exact: false,
  lipschitz: SQRT2_LIPSCHITZ,
  glsl: (da, db, a) => `fOpDifferenceChamfer(${da}, ${db}, ${a.k})`,
  cpu: (da, db, a) => fOpDifferenceChamfer(da, db, a.k),
  blend: { glsl: (da, db, a) => blendRampGlsl(`-(${db}) - ${da}`, a.k), cpu: (da, db, a) => blendRamp(-db - da, a.k) },
  bounds: (ba) => ba,
});

export const roundSubtraction = combine({
  id: 'op.roundSubtraction',
  title: 'Round Subtraction',
  category: 'combine',
  doc: 'Shape a with shape b cut out of it, the cut edges rounded to radius r.',
  source: `${HG_SDF_SOURCE}, fOpDifferenceRound`,
  params: [ROUND_PARAM],
  lib: ['fOpDifferenceRound'],
  exact: false,
  lipschitz: SQRT2_LIPSCHITZ,
  glsl: (da, db, a) => `fOpDifferenceRound(${da}, ${db}, ${a.r})`,
  cpu: (da, db, a) => fOpDifferenceRound(da, db, a.r),
  blend: { glsl: (da, db, a) => blendRampGlsl(`-(${db}) - ${da}`, a.r), cpu: (da, db, a) => blendRamp(-db - da, a.r) },
  bounds: (ba) => ba,
});
