import { length, maxComp, minComp } from '../../math/glslMath.js';
import { primitive } from '../types.js';

export const ellipsoid = primitive({
  id: 'sdf.ellipsoid',
  title: 'Ellipsoid',
  category: 'primitives',
  doc: 'An axis-aligned ellipsoid with the given semi-axes (a bound, not exact).',
  source: 'Quilez, "Ellipsoid SDF" (iquilezles.org/articles/ellipsoids)',
  params: [
    {
      name: 'radii',
      type: 'vec3',
      default: [0.6, 0.4, 0.3],
      min: 0.001,
      max: 100,
      step: 0.01,
      doc: 'Semi-axes along x, y and z',
    },
  ],
  lib: ['sdEllipsoid'],
  exact: false,
  /*
   * Outside, f = k0 (k0 - 1) / k1 never exceeds the distance (k0 is convex and f is its Newton step),
   * but far out it turns quickly with direction: with rho = max/min semi-axis, sup |grad f| is 1 up to
   * rho ~ 1.4, then 1.21 at rho = 2, 37.54 at rho = 10, and 2/(3 sqrt 3) rho^2 - 0.96 for large rho
   * (reached far out, just off the long axis). 1 + 0.385 (rho^2 - 1) is above it for every rho.
   * Inside, f = (k0 - 1) min(r) has |grad f| <= 1.
   */
  lipschitz: (a) => {
    const rho = maxComp(a.radii) / minComp(a.radii);
    return 1 + 0.385 * (rho * rho - 1);
  },
  glsl: (p, a) => `sdEllipsoid(${p}, ${a.radii})`,
  cpu: (p, a) => {
    const r = a.radii;
    const k0 = length([p[0] / r[0], p[1] / r[1], p[2] / r[2]]);
    if (k0 < 1) return (k0 - 1) * minComp(r);
    const k1 = length([p[0] / (r[0] * r[0]), p[1] / (r[1] * r[1]), p[2] / (r[2] * r[2])]);
    return (k0 * (k0 - 1)) / k1;
  },
  bounds: (a) => ({ center: [0, 0, 0], radius: maxComp(a.radii) }),
});
