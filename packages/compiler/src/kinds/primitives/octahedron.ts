import type { Vec3 } from '@sdfgraph/graph';
import { clamp, length, vabs } from '../../math/glslMath.js';
import { primitive } from '../types.js';

export const octahedron = primitive({
  id: 'sdf.octahedron',
  title: 'Octahedron',
  category: 'primitives',
  doc: 'A regular octahedron with its six corners on the axes.',
  source: 'Quilez, "Distance functions" (iquilezles.org/articles/distfunctions)',
  params: [
    {
      name: 'size',
      type: 'float',
      default: 0.5,
      min: 0.001,
      max: 100,
      step: 0.01,
      doc: 'Distance from the centre to each corner',
    },
  ],
  lib: ['sdOctahedron'],
  exact: true,
  lipschitz: () => 1,
  glsl: (p, a) => `sdOctahedron(${p}, ${a.size})`,
  cpu: (p0, a) => {
    const s = a.size;
    const p = vabs(p0);
    const m = p[0] + p[1] + p[2] - s;
    // Rotate the axes so that the one whose face region we are past comes first; else the face is nearest.
    let q: Vec3;
    if (3 * p[0] < m) q = [p[0], p[1], p[2]];
    else if (3 * p[1] < m) q = [p[1], p[2], p[0]];
    else if (3 * p[2] < m) q = [p[2], p[0], p[1]];
    else return m * 0.57735027;
    const k = clamp(0.5 * (q[2] - q[1] + s), 0, s);
    return length([q[0], q[1] - s + k, q[2] - k]);
  },
  bounds: (a) => ({ center: [0, 0, 0], radius: a.size }),
});
