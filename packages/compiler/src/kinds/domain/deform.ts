import type { Vec3 } from '@sdfgraph/graph';
import { length, sub, vclamp, vmax } from '../../math/glslMath.js';
import { aroundAxis } from '../../math/bounds.js';
import { domain } from '../types.js';
import { polySinCos } from '../../math/trig.js';

/** CPU twin of shaders/lib/domain/opTwist. */
export function opTwist(p: Vec3, k: number): Vec3 {
  const [s, c] = polySinCos(k * p[1]);
  return [c * p[0] + s * p[2], p[1], -s * p[0] + c * p[2]];
}

/** CPU twin of shaders/lib/domain/opCheapBend. */
export function opCheapBend(p: Vec3, k: number): Vec3 {
  const [s, c] = polySinCos(k * p[0]);
  return [c * p[0] + s * p[1], -s * p[0] + c * p[1], p[2]];
}

/** CPU twin of shaders/lib/domain/opElongate. */
export function opElongate(p: Vec3, h: Vec3): Vec3 {
  const e = vmax(h, 0);
  return sub(p, vclamp(p, [-e[0], -e[1], -e[2]], e));
}

/**
 * The Lipschitz factor of a twist with b = |k| * extent. The point map's Jacobian is, up to rotations,
 * [[I, w], [0, 1]] with |w| = b (the y column gains the swirl), whose largest singular value is
 * b/2 + sqrt(1 + b^2/4); sqrt(1 + b^2), the norm of that column alone, is slightly too small.
 */
export const twistLipschitz = (k: number, extent: number): number => {
  const b = Math.abs(k * extent);
  return b / 2 + Math.sqrt(1 + (b * b) / 4);
};

/**
 * A bend's Jacobian is R (I + u e_x^T) with |u| = |k| * (distance from the z axis): norm at most 1 + |u|,
 * reached on the concave side.
 */
export const bendLipschitz = (k: number, extent: number): number => 1 + Math.abs(k * extent);

// The stretch of a twist or bend grows with the distance from its axis, and `lipschitz` sees only params,
// so the node asks how far out its shape reaches; beyond that radius the march may overstep.
const EXTENT = {
  name: 'extent',
  type: 'float',
  default: 1,
  min: 0,
  max: 1000,
  step: 0.01,
  doc: 'How far the shape reaches from the axis (sets the safe step)',
} as const;

export const twist = domain({
  id: 'domain.twist',
  title: 'Twist',
  category: 'domain',
  doc: 'Twists its shape around the y axis by k radians per unit of height.',
  source: 'Quilez, "Distance functions" (iquilezles.org/articles/distfunctions), opTwist',
  params: [
    { name: 'k', type: 'float', default: 1, min: -20, max: 20, step: 0.01, doc: 'Radians per unit height' },
    EXTENT,
  ],
  lib: ['opTwist'],
  exact: false,
  lipschitz: (a) => twistLipschitz(a.k, a.extent),
  point: { glsl: (p, a) => `opTwist(${p}, ${a.k})`, cpu: (p, a) => opTwist(p, a.k) },
  bounds: (child) => aroundAxis(child, 1),
});

export const bend = domain({
  id: 'domain.bend',
  title: 'Bend',
  category: 'domain',
  doc: 'Bends its shape in the xy plane by k radians per unit along x.',
  source: 'Quilez, "Distance functions" (iquilezles.org/articles/distfunctions), opCheapBend',
  params: [
    { name: 'k', type: 'float', default: 0.5, min: -20, max: 20, step: 0.01, doc: 'Radians per unit along x' },
    EXTENT,
  ],
  lib: ['opCheapBend'],
  exact: false,
  lipschitz: (a) => bendLipschitz(a.k, a.extent),
  point: { glsl: (p, a) => `opCheapBend(${p}, ${a.k})`, cpu: (p, a) => opCheapBend(p, a.k) },
  // The bend turns p.xy about the z axis, keeping |p.xy| and p.z.
  bounds: (child) => aroundAxis(child, 2),
});

export const elongate = domain({
  id: 'domain.elongate',
  title: 'Elongate',
  category: 'domain',
  doc: 'Stretches its shape by h on each side of its centre planes, keeping its ends.',
  source: 'Quilez, "Distance functions" (iquilezles.org/articles/distfunctions), opElongate (general form)',
  params: [
    {
      name: 'h',
      type: 'vec3',
      default: [0.5, 0, 0],
      min: 0,
      max: 100,
      step: 0.01,
      doc: 'Stretch on each side, per axis',
    },
  ],
  lib: ['opElongate'],
  // Exact outside; inside the stretched core the distance is held at the child's value at its centre.
  exact: false,
  lipschitz: () => 1,
  point: { glsl: (p, a) => `opElongate(${p}, ${a.h})`, cpu: (p, a) => opElongate(p, a.h) },
  bounds: (child, a) => (child ? { center: child.center, radius: child.radius + length(vmax(a.h, 0)) } : null),
});
