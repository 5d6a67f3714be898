import type { Vec3 } from '@sdfgraph/graph';
import { add, cross, dot, length, radians, scale } from '../../math/glslMath.js';
import { domain } from '../types.js';
import { polySinCos } from '../../math/trig.js';

/** CPU twin of shaders/lib/domain/opRotateAxis: turns p by -angle (degrees) about axis (Rodrigues). */
export function opRotateAxis(p: Vec3, axis: Vec3, angle: number): Vec3 {
  const l = length(axis);
  const k: Vec3 = l > 1e-6 ? scale(axis, 1 / l) : [0, 1, 0];
  const [sn, c] = polySinCos(radians(angle));
  const s = -sn;
  return add(add(scale(p, c), scale(cross(k, p), s)), scale(k, dot(k, p) * (1 - c)));
}

// Forward rotations about one axis by (c, s) = (cos, sin) of the angle; (c, -s) turns back.
const rotX = (p: Vec3, c: number, s: number): Vec3 => [p[0], c * p[1] - s * p[2], s * p[1] + c * p[2]];
const rotY = (p: Vec3, c: number, s: number): Vec3 => [c * p[0] + s * p[2], p[1], -s * p[0] + c * p[2]];
const rotZ = (p: Vec3, c: number, s: number): Vec3 => [c * p[0] - s * p[1], s * p[0] + c * p[1], p[2]];
const cs = (deg: number): [number, number] => {
  const [s, c] = polySinCos(radians(deg));
  return [c, s];
};

/** CPU twin of shaders/lib/domain/opRotateEuler: R^T p for R = Rx * Ry * Rz (three.js order 'XYZ'). */
export function opRotateEuler(p: Vec3, degrees: Vec3): Vec3 {
  const [cx, sx] = cs(degrees[0]);
  const [cy, sy] = cs(degrees[1]);
  const [cz, sz] = cs(degrees[2]);
  return rotZ(rotY(rotX(p, cx, -sx), cy, -sy), cz, -sz);
}

/** R p for R = Rx * Ry * Rz: where the node moves its child's bound centre. */
export function eulerForward(p: Vec3, degrees: Vec3): Vec3 {
  const [cx, sx] = cs(degrees[0]);
  const [cy, sy] = cs(degrees[1]);
  const [cz, sz] = cs(degrees[2]);
  return rotX(rotY(rotZ(p, cz, sz), cy, sy), cx, sx);
}

export const rotate = domain({
  id: 'domain.rotate',
  title: 'Rotate',
  category: 'domain',
  doc: 'Turns its shape by an angle (degrees) about an axis through the origin.',
  source: "Rodrigues' rotation formula (en.wikipedia.org/wiki/Rodrigues'_rotation_formula)",
  params: [
    {
      name: 'axis',
      type: 'vec3',
      default: [0, 1, 0],
      min: -1,
      max: 1,
      step: 0.01,
      doc: 'Rotation axis (normalized; zero means y)',
    },
    {
      name: 'angle',
      type: 'float',
      default: 0,
      min: -360,
      max: 360,
      step: 1,
      doc: 'Degrees, right-handed (counter-clockwise seen from the axis tip)',
    },
  ],
  lib: ['opRotateAxis'],
  exact: true,
  lipschitz: () => 1,
  point: {
    glsl: (p, a) => `opRotateAxis(${p}, ${a.axis}, ${a.angle})`,
    cpu: (p, a) => opRotateAxis(p, a.axis, a.angle),
  },
  bounds: (child, a) => (child ? { center: opRotateAxis(child.center, a.axis, -a.angle), radius: child.radius } : null),
});

export const rotateEuler = domain({
  id: 'domain.rotateEuler',
  title: 'Rotate (Euler)',
  category: 'domain',
  doc: 'Turns its shape by Euler angles in degrees, order XYZ as in three.js (R = Rx * Ry * Rz).',
  source: 'three.js Euler order XYZ (threejs.org/docs/#api/en/math/Euler)',
  params: [
    { name: 'angles', type: 'vec3', default: [0, 0, 0], min: -360, max: 360, step: 1, doc: 'Degrees about x, y, z' },
  ],
  lib: ['opRotateEuler'],
  exact: true,
  lipschitz: () => 1,
  point: { glsl: (p, a) => `opRotateEuler(${p}, ${a.angles})`, cpu: (p, a) => opRotateEuler(p, a.angles) },
  bounds: (child, a) => (child ? { center: eulerForward(child.center, a.angles), radius: child.radius } : null),
});
