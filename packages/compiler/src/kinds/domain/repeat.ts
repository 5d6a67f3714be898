import type { Vec3 } from '@sdfgraph/graph';
import { length, length2, mod, mul, sub, vclamp, vfloor, vmax } from '../../math/glslMath.js';
import { aroundAxis } from '../../math/bounds.js';
import { domain } from '../types.js';
import { polySinCos } from '../../math/trig.js';

/*
 * Repetition evaluates only the copy in the point's own cell and ignores its neighbours: never exact, and
 * a safe bound only while the child stays well inside its cell (Quilez's caveat). Within a cell the map is
 * a translation or rotation, so the Lipschitz factor stays 1.
 */

const cellIndex = (p: Vec3, s: Vec3): Vec3 =>
  vfloor([p[0] / Math.max(s[0], 1e-6) + 0.5, p[1] / Math.max(s[1], 1e-6) + 0.5, p[2] / Math.max(s[2], 1e-6) + 0.5]);

/** CPU twin of shaders/lib/domain/opRep. */
export function opRep(p: Vec3, c: Vec3): Vec3 {
  const s = vmax(c, 0);
  return sub(p, mul(s, cellIndex(p, s)));
}

/** CPU twin of shaders/lib/domain/opRepLim. */
export function opRepLim(p: Vec3, c: Vec3, l: Vec3): Vec3 {
  const s = vmax(c, 0);
  const n = vmax(l, 0);
  return sub(p, mul(s, vclamp(cellIndex(p, s), [-n[0], -n[1], -n[2]], n)));
}

/** CPU twin of shaders/lib/domain/opRepPolar. */
export function opRepPolar(p: Vec3, n: number): Vec3 {
  const r = length2(p[0], p[2]);
  if (r <= 0) return p;
  const sector = 6.283185307179586 / Math.max(n, 1);
  const a = mod(Math.atan2(p[2], p[0]) + 0.5 * sector, sector) - 0.5 * sector;
  const [s, c] = polySinCos(a);
  return [r * c, p[1], r * s];
}

const PERIOD = {
  name: 'period' as const,
  type: 'vec3' as const,
  default: [2, 2, 2] as Vec3,
  min: 0,
  max: 1000,
  step: 0.01,
  doc: 'Cell size per axis; 0 leaves that axis unrepeated',
};

export const repeat = domain({
  id: 'domain.repeat',
  title: 'Repeat',
  category: 'domain',
  doc: 'Repeats its shape forever on a grid; keep the shape inside one cell.',
  source: 'Quilez, "Distance functions" (iquilezles.org/articles/distfunctions), opRepetition',
  params: [PERIOD],
  lib: ['opRep'],
  exact: false,
  lipschitz: () => 1,
  point: { glsl: (p, a) => `opRep(${p}, ${a.period})`, cpu: (p, a) => opRep(p, a.period) },
  bounds: (child, a) => (a.period.some((c) => c > 0) ? null : child),
});

export const repeatLimited = domain({
  id: 'domain.repeatLimited',
  title: 'Repeat (limited)',
  category: 'domain',
  doc: 'Repeats its shape on a grid of 2 * count + 1 cells per axis, centred on the origin.',
  source: 'Quilez, "Distance functions" (iquilezles.org/articles/distfunctions), opLimitedRepetition',
  params: [
    PERIOD,
    {
      name: 'count',
      type: 'vec3',
      default: [1, 1, 1],
      min: 0,
      max: 100,
      step: 1,
      doc: 'Copies on each side of the centre, per axis',
    },
  ],
  lib: ['opRepLim'],
  exact: false,
  lipschitz: () => 1,
  // Copies sit at offsets s * n with |n_i| <= count_i.
  bounds: (child, a) =>
    child ? { center: child.center, radius: child.radius + length(mul(vmax(a.period, 0), vmax(a.count, 0))) } : null,
  point: { glsl: (p, a) => `opRepLim(${p}, ${a.period}, ${a.count})`, cpu: (p, a) => opRepLim(p, a.period, a.count) },
});

export const repeatPolar = domain({
  id: 'domain.repeatPolar',
  title: 'Repeat (polar)',
  category: 'domain',
  doc: 'Repeats its shape n times around the y axis; place it off the axis along +x, inside one sector.',
  source: 'hg_sdf / Mercury, pModPolar (mercury.sexy/hg_sdf)',
  params: [{ name: 'n', type: 'int', default: 6, min: 1, max: 64, step: 1, doc: 'Number of copies' }],
  lib: ['opRepPolar'],
  exact: false,
  lipschitz: () => 1,
  point: { glsl: (p, a) => `opRepPolar(${p}, ${a.n})`, cpu: (p, a) => opRepPolar(p, a.n) },
  // Tighter than aroundOrigin: turning about y keeps the height and the distance from the axis.
  bounds: (child) => aroundAxis(child, 1),
});
