import { clamp, dot, length, scale, sub } from '../../math/glslMath.js';
import { enclose, sphereAt } from '../../math/bounds.js';
import { primitive } from '../types.js';

export const capsule = primitive({
  id: 'sdf.capsule',
  title: 'Capsule',
  category: 'primitives',
  doc: 'A line segment between two points, thickened by a radius.',
  source: 'Quilez, "Distance functions" (iquilezles.org/articles/distfunctions)',
  params: [
    {
      name: 'a',
      type: 'vec3',
      default: [0, -0.5, 0],
      min: -100,
      max: 100,
      step: 0.01,
      doc: 'First end of the segment',
    },
    {
      name: 'b',
      type: 'vec3',
      default: [0, 0.5, 0],
      min: -100,
      max: 100,
      step: 0.01,
      doc: 'Second end of the segment',
    },
    { name: 'radius', type: 'float', default: 0.25, min: 0.001, max: 100, step: 0.01 },
  ],
  lib: ['sdCapsule'],
  exact: true,
  lipschitz: () => 1,
  glsl: (p, a) => `sdCapsule(${p}, ${a.a}, ${a.b}, ${a.radius})`,
  cpu: (p, a) => {
    const pa = sub(p, a.a);
    const ba = sub(a.b, a.a);
    const h = clamp(dot(pa, ba) / Math.max(dot(ba, ba), 1e-12), 0, 1);
    return length(sub(pa, scale(ba, h))) - a.radius;
  },
  bounds: (a) => enclose(sphereAt(a.a, a.radius), sphereAt(a.b, a.radius)),
});
