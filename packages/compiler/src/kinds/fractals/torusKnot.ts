import { clamp, length2 } from '../../math/glslMath.js';
import { primitive } from '../types.js';
import { polySinCos } from '../../math/trig.js';

const TAU = 6.283185307179586;
/** 4 sin^2(x/2) (1 + CF sin^2(x/2)) equals x^2 at x = pi (used where a family has a single crossing). */
const CF = 1.4674011002723395;

/** Whole turns within the loop caps (1..8), as the GLSL rounds a driven p or q. */
const turns = (x: number): number => clamp(Math.floor(x + 0.5), 1, 8);

/** [cos x, sin x] (the GLSL swizzles polySinCos(x).yx). */
const cosSin = (x: number): [number, number] => {
  const [s, c] = polySinCos(x);
  return [c, s];
};

/**
 * Lipschitz factor of the knot without displacement, from a cone test (the largest ratio of the function to the
 * distance to its own zero set, over sampled points and 30 (p, q, radii) sets): at most 1.04 for p >= 2 while
 * minorRadius + tubeRadius <= 0.75 majorRadius, up to 1.58 for p = 1, up to 1.32 when the strands crowd the axis
 * (minorRadius + tubeRadius = 0.9 majorRadius; the crowd term gives 1.75 there).
 */
export function torusKnotLipschitz(p: number, majorRadius: number, minorRadius: number, tubeRadius: number): number {
  const crowd = Math.max(0, (minorRadius + tubeRadius) / majorRadius - 0.75);
  return (p < 1.5 ? 1.7 : 1.15) + 4 * crowd;
}

/**
 * The paper's knot: a tube around the (p,q) torus knot on the torus of radii (majorRadius, minorRadius) in the
 * xz plane. The curve crosses each meridian half-plane p times and each cone of constant tube angle q times; from
 * every crossing the offset of the point is measured across the strand on the locally flattened torus (the strand
 * is a straight line there, at the angle given by its tangent), and the nearest wins. The meridian family alone
 * overestimates near the axis, where the meridian angle is meaningless; the cone family is tight there.
 */
export const torusKnot = primitive({
  id: 'fractal.torusKnot',
  title: 'Torus Knot',
  category: 'fractals',
  doc:
    "A tube around the (p,q) torus knot (the paper's fourth scene) with an optional sine displacement. A bound; " +
    'Lipschitz about 1.15 plus amplitude * frequency.',
  source:
    'sdfgraph (crossing construction, see torusKnot.ts); displacement after Quilez, "Distance functions" (iquilezles.org/articles/distfunctions)',
  params: [
    { name: 'p', type: 'int', default: 2, min: 1, max: 8, step: 1, doc: 'Turns around the axis (hard cap 8)' },
    {
      name: 'q',
      type: 'int',
      default: 3,
      min: 1,
      max: 8,
      step: 1,
      doc: 'Turns through the hole (hard cap 8); coprime with p for a knot',
    },
    {
      name: 'majorRadius',
      type: 'float',
      default: 1,
      min: 0.01,
      max: 100,
      step: 0.01,
      doc: "Radius of the torus's centre circle",
    },
    {
      name: 'minorRadius',
      type: 'float',
      default: 0.4,
      min: 0,
      max: 100,
      step: 0.01,
      doc: 'Radius of the torus the knot winds on; keep minor + tube below major',
    },
    {
      name: 'tubeRadius',
      type: 'float',
      default: 0.15,
      min: 0.001,
      max: 10,
      step: 0.01,
      doc: "Thickness of the knot's tube",
    },
    {
      name: 'amplitude',
      type: 'float',
      default: 0.03,
      min: -1,
      max: 1,
      step: 0.001,
      doc: 'Displacement amplitude; 0 is none',
    },
    {
      name: 'frequency',
      type: 'float',
      default: 10,
      min: 0,
      max: 100,
      step: 0.1,
      doc: 'Displacement frequency (radians per unit)',
    },
  ],
  lib: ['sdTorusKnot'],
  exact: false,
  // |grad (A sin fx sin fy sin fz)| <= |A| f: the squared gradient is multilinear in the sin^2 terms, at most 1 at a corner
  lipschitz: (a) =>
    torusKnotLipschitz(turns(a.p), a.majorRadius, a.minorRadius, a.tubeRadius) + Math.abs(a.amplitude) * a.frequency,
  glsl: (p, a) =>
    `sdTorusKnot(${p}, ${a.p}, ${a.q}, ${a.majorRadius}, ${a.minorRadius}, ${a.tubeRadius}, ${a.amplitude}, ${a.frequency})`,
  cpu: (pos, a) => {
    const { majorRadius: R, minorRadius: m, tubeRadius: r } = a;
    const p = turns(a.p);
    const q = turns(a.q);
    const rho = length2(pos[0], pos[2]);
    const vx = rho - R;
    const vy = pos[1];
    const lv = length2(vx, vy);
    const uphi = rho > 0 ? [pos[0] / rho, pos[2] / rho] : [1, 0];
    const uth = lv > 0 ? [vx / lv, vy / lv] : [1, 0];
    const phi = rho > 0 ? Math.atan2(pos[2], pos[0]) : 0;
    const th = lv > 0 ? Math.atan2(vy, vx) : 0;
    const dt = lv - m;
    const aq = m * q;
    let d2 = 1e20;
    let e = cosSin((q * phi) / p);
    const de = cosSin((TAU * q) / p);
    const cp = p < 1.5 ? CF : 0;
    for (let k = 0; k < 8; k++) {
      if (k >= p) break;
      const rc = (R + m * e[0]) * p;
      const wx = uth[0] - e[0];
      const wy = uth[1] - e[1];
      const s2 = 0.25 * (wx * wx + wy * wy);
      d2 = Math.min(d2, dt * dt + 4 * lv * m * ((rc * rc) / (rc * rc + aq * aq)) * s2 * (1 + cp * s2));
      e = [e[0] * de[0] - e[1] * de[1], e[0] * de[1] + e[1] * de[0]];
    }
    const rs = R + m * uth[0];
    const rp = rs * p;
    const kq = (aq * aq) / (rp * rp + aq * aq);
    let g = cosSin((p * th) / q);
    const dg = cosSin((TAU * p) / q);
    const cq = q < 1.5 ? CF : 0;
    for (let j = 0; j < 8; j++) {
      if (j >= q) break;
      const wx = uphi[0] - g[0];
      const wy = uphi[1] - g[1];
      const s2 = 0.25 * (wx * wx + wy * wy);
      d2 = Math.min(d2, dt * dt + 4 * rho * rs * kq * s2 * (1 + cq * s2));
      g = [g[0] * dg[0] - g[1] * dg[1], g[0] * dg[1] + g[1] * dg[0]];
    }
    const d = Math.sqrt(Math.max(d2, 0)) - r;
    const f = a.frequency;
    return d + a.amplitude * polySinCos(f * pos[0])[0] * polySinCos(f * pos[1])[0] * polySinCos(f * pos[2])[0];
  },
  bounds: (a) => ({ center: [0, 0, 0], radius: a.majorRadius + a.minorRadius + a.tubeRadius + Math.abs(a.amplitude) }),
});
