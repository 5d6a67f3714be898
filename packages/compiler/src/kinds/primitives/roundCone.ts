import { length, length2 } from '../../math/glslMath.js';
import { enclose, sphereAt } from '../../math/bounds.js';
import { primitive } from '../types.js';

export const roundCone = primitive({
  id: 'sdf.roundCone',
  title: 'Round Cone',
  category: 'primitives',
  doc: 'The smooth hull of two spheres on the y axis, one at the origin and one above it.',
  source: 'Quilez, "Distance functions" (iquilezles.org/articles/distfunctions)',
  params: [
    {
      name: 'bottomRadius',
      type: 'float',
      default: 0.4,
      min: 0.001,
      max: 100,
      step: 0.01,
      doc: 'Radius of the sphere at the origin',
    },
    {
      name: 'topRadius',
      type: 'float',
      default: 0.15,
      min: 0.001,
      max: 100,
      step: 0.01,
      doc: 'Radius of the sphere at (0, height, 0)',
    },
    {
      name: 'height',
      type: 'float',
      default: 1,
      min: 0.001,
      max: 100,
      step: 0.01,
      doc: 'Distance between the sphere centres',
    },
  ],
  lib: ['sdRoundCone'],
  exact: true,
  lipschitz: () => 1,
  glsl: (p, a) => `sdRoundCone(${p}, ${a.bottomRadius}, ${a.topRadius}, ${a.height})`,
  cpu: (p, a) => {
    const r1 = a.bottomRadius;
    const r2 = a.topRadius;
    const h = a.height;
    const b = (r1 - r2) / h;
    // One sphere holds the other: the hull is the larger sphere.
    if (b >= 1) return length(p) - r1;
    if (b <= -1) return length([p[0], p[1] - h, p[2]]) - r2;
    const aa = Math.sqrt(1 - b * b);
    const qx = length2(p[0], p[2]);
    const qy = p[1];
    const k = qx * -b + qy * aa;
    if (k < 0) return length2(qx, qy) - r1;
    if (k > aa * h) return length2(qx, qy - h) - r2;
    return qx * aa + qy * b - r1;
  },
  bounds: (a) => enclose(sphereAt([0, 0, 0], a.bottomRadius), sphereAt([0, a.height, 0], a.topRadius)),
});
