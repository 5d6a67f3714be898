import type { Vec3 } from '@sdfgraph/graph';
import { length, maxComp, minComp, sub, vabs, vmax } from '../../math/glslMath.js';
import { primitive } from '../types.js';

/** Exact distance to a box of half extents -q (sdBox's tail), one bar of the frame. */
const bar = (q: Vec3): number => length(vmax(q, 0)) + Math.min(maxComp(q), 0);

export const boxFrame = primitive({
  id: 'sdf.boxFrame',
  title: 'Box Frame',
  category: 'primitives',
  doc: 'The twelve edges of an axis-aligned box, as square bars.',
  source: 'Quilez, "Distance functions" (iquilezles.org/articles/distfunctions)',
  params: [
    {
      name: 'size',
      type: 'vec3',
      default: [0.5, 0.5, 0.5],
      min: 0.001,
      max: 100,
      step: 0.01,
      doc: 'Outer half extents',
    },
    {
      name: 'thickness',
      type: 'float',
      default: 0.025,
      min: 0.001,
      max: 100,
      step: 0.005,
      doc: 'Half the width of each bar, at most half the smallest half extent (where bars meet, the inside distance is only a bound)',
    },
  ],
  lib: ['sdBoxFrame'],
  // Exact outside; inside too while the bars do not meet (see thickness).
  exact: true,
  lipschitz: () => 1,
  glsl: (p, a) => `sdBoxFrame(${p}, ${a.size}, ${a.thickness})`,
  cpu: (p0, a) => {
    const e = Math.min(a.thickness, 0.5 * minComp(a.size));
    const p = sub(vabs(p0), a.size);
    const q = sub(vabs(p.map((c) => c + e) as Vec3), [e, e, e]);
    return Math.min(Math.min(bar([p[0], q[1], q[2]]), bar([q[0], p[1], q[2]])), bar([q[0], q[1], p[2]]));
  },
  bounds: (a) => ({ center: [0, 0, 0], radius: length(a.size) }),
});
