import { clamp, length2, sign } from '../../math/glslMath.js';
import { primitive } from '../types.js';

/** sdHexPrism's constants, as written in the GLSL: -cos 30, sin 30, tan 30. */
const KX = -0.8660254;
const KY = 0.5;
const KZ = 0.5773503;

export const hexPrism = primitive({
  id: 'sdf.hexPrism',
  title: 'Hex Prism',
  category: 'primitives',
  doc: 'A hexagonal prism along the z axis, flat sides facing ±y.',
  source: 'Quilez, "Distance functions" (iquilezles.org/articles/distfunctions)',
  params: [
    {
      name: 'radius',
      type: 'float',
      default: 0.5,
      min: 0.001,
      max: 100,
      step: 0.01,
      doc: 'Distance from the axis to the flat sides',
    },
    {
      name: 'halfLength',
      type: 'float',
      default: 0.5,
      min: 0.001,
      max: 100,
      step: 0.01,
      doc: 'Half the length along z',
    },
  ],
  lib: ['sdHexPrism'],
  exact: true,
  lipschitz: () => 1,
  glsl: (p, a) => `sdHexPrism(${p}, vec2(${a.radius}, ${a.halfLength}))`,
  cpu: (p, a) => {
    const hx = a.radius;
    let px = Math.abs(p[0]);
    let py = Math.abs(p[1]);
    const pz = Math.abs(p[2]);
    // Fold the point into the sector of the top side.
    const f = 2 * Math.min(KX * px + KY * py, 0);
    px -= f * KX;
    py -= f * KY;
    const dx = length2(px - clamp(px, -KZ * hx, KZ * hx), py - hx) * sign(py - hx);
    const dy = pz - a.halfLength;
    return Math.min(Math.max(dx, dy), 0) + length2(Math.max(dx, 0), Math.max(dy, 0));
  },
  // The corners lie at radius * 2 / sqrt(3) from the axis.
  bounds: (a) => ({ center: [0, 0, 0], radius: length2((a.radius * 2) / Math.sqrt(3), a.halfLength) * (1 + 1e-6) }),
});
