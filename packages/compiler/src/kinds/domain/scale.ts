import type { Vec3 } from '@sdfgraph/graph';
import { length, scale as vscale, vabs, vmix } from '../../math/glslMath.js';
import { domain } from '../types.js';

export const scale = domain({
  id: 'domain.scale',
  title: 'Scale',
  category: 'domain',
  doc: 'Resizes its shape uniformly about the origin; the distance stays exact.',
  source: 'Quilez, "Distance functions" (iquilezles.org/articles/distfunctions), opScale',
  params: [{ name: 's', type: 'float', default: 1, min: 0.001, max: 100, step: 0.01, doc: 'Scale factor' }],
  lib: [],
  exact: true,
  // d(p / s) * |s| has gradient grad d / s * |s|: unchanged.
  lipschitz: () => 1,
  point: { glsl: (p, a) => `(${p} / ${a.s})`, cpu: (p, a) => [p[0] / a.s, p[1] / a.s, p[2] / a.s] },
  distance: { glsl: (d, _p, a) => `(${d} * abs(${a.s}))`, cpu: (d, _p, a) => d * Math.abs(a.s) },
  bounds: (child, a) => (child ? { center: vscale(child.center, a.s), radius: child.radius * Math.abs(a.s) } : null),
});

export const mirror = domain({
  id: 'domain.mirror',
  title: 'Mirror',
  category: 'domain',
  doc: 'Reflects the positive side of its shape onto the negative side of the chosen axes.',
  source: 'Quilez, "Distance functions" (iquilezles.org/articles/distfunctions), opSymX / opSymXZ',
  params: [
    { name: 'x', type: 'bool', default: true },
    { name: 'y', type: 'bool', default: false },
    { name: 'z', type: 'bool', default: false },
  ],
  lib: [],
  // Exact only when the child lies on the positive side; otherwise it underestimates (still a bound).
  exact: false,
  lipschitz: () => 1,
  point: {
    glsl: (p, a) => `mix(${p}, abs(${p}), vec3(${a.x}, ${a.y}, ${a.z}))`,
    cpu: (p, a) => vmix(p, vabs(p), [a.x, a.y, a.z]),
  },
  // Every image point q has |q - c'| = |s - c'| for some child point s, with c' = c zeroed on the mirrored
  // axes, so radius r + |c - c'| encloses them all.
  bounds: (child, a) => {
    if (!child) return null;
    const m = [a.x, a.y, a.z];
    const center = child.center.map((c, i) => (m[i] ? 0 : c)) as Vec3;
    const moved = child.center.map((c, i) => (m[i] ? c : 0)) as Vec3;
    return { center, radius: child.radius + length(moved) };
  },
});
