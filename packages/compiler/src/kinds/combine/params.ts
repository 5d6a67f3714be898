/** The blend-size params the soft combinators share. */
export const K_PARAM = {
  name: 'k',
  type: 'float',
  default: 0.25,
  min: 0,
  max: 10,
  step: 0.01,
  doc: 'Blend radius',
} as const;
export const CHAMFER_PARAM = {
  name: 'k',
  type: 'float',
  default: 0.25,
  min: 0,
  max: 10,
  step: 0.01,
  doc: 'Chamfer size',
} as const;
export const ROUND_PARAM = {
  name: 'r',
  type: 'float',
  default: 0.25,
  min: 0,
  max: 10,
  step: 0.01,
  doc: 'Fillet radius',
} as const;

export const SMIN_SOURCE = 'Quilez, "Smooth minimum" (iquilezles.org/articles/smin)';
export const HG_SDF_SOURCE = 'hg_sdf / Mercury, "hg_sdf" (mercury.sexy/hg_sdf)';

/**
 * Chamfer and round blends are not 1-Lipschitz: where both children's gradients line up (one shape
 * just inside the other), (grad a + grad b) / sqrt(2) reaches sqrt(2).
 */
export const SQRT2_LIPSCHITZ = (): number => Math.SQRT2;
