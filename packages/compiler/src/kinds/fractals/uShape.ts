import { length, length2 } from '../../math/glslMath.js';
import { primitive } from '../types.js';

export const uShape = primitive({
  id: 'fractal.uShape',
  title: 'U-Shape',
  category: 'fractals',
  doc: "The paper's U-shape: a round tube along two vertical legs joined by a half torus below the origin, opening up +y. Exact.",
  source:
    'Quilez, "Distance functions" (iquilezles.org/articles/distfunctions): capsule and torus, the bend folded onto the legs as in his sdU',
  params: [
    {
      name: 'width',
      type: 'float',
      default: 1,
      min: 0.001,
      max: 100,
      step: 0.01,
      doc: "Distance between the legs' centre lines",
    },
    {
      name: 'height',
      type: 'float',
      default: 1,
      min: 0,
      max: 100,
      step: 0.01,
      doc: 'Length of the straight legs above the bend',
    },
    { name: 'radius', type: 'float', default: 0.15, min: 0.001, max: 10, step: 0.01, doc: 'Tube radius' },
  ],
  lib: ['sdUShape'],
  exact: true,
  lipschitz: () => 1,
  glsl: (p, a) => `sdUShape(${p}, ${a.width}, ${a.height}, ${a.radius})`,
  cpu: (p, a) => {
    const R = 0.5 * a.width;
    // above y = 0 the nearest curve point is on a leg (mirror x); below, on the lower half circle
    const x = p[1] > 0 ? Math.abs(p[0]) : length2(p[0], p[1]);
    return length([x - R, Math.max(p[1] - a.height, 0), p[2]]) - a.radius;
  },
  // centre halfway between the bend's bottom (-R) and the legs' tops (height): the farthest curve points are the
  // leg tops and the bottom, both (height + R) / 2 + R-ish away; the tube adds its radius
  bounds: (a) => {
    const R = 0.5 * a.width;
    const cy = (a.height - R) / 2;
    return { center: [0, cy, 0], radius: Math.hypot(R, (a.height + R) / 2) + a.radius };
  },
});
