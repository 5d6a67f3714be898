import type { Vec3 } from '@sdfgraph/graph';
import { length, maxComp, vabs, vmax } from '../../math/glslMath.js';
import { primitive } from '../types.js';
import { polySinCos } from '../../math/trig.js';
import { foldTetra, tetraPlanes } from './tetra.js';

/** Fold options; the index reaches GLSL and the CPU as a float. */
export const KIFS_FOLDS = ['box', 'tetrahedral', 'octahedral', 'menger'] as const;

const DEG = 0.017453292519943295;

/** Folds `z` in place by the fold with index `fold` (0 box, 1 tetrahedral, 2 octahedral, 3 menger). */
function foldKifs(z: Vec3, fold: number): void {
  let t: number;
  if (fold < 0.5) {
    for (let j = 0; j < 3; j++) z[j] = Math.abs(z[j]);
  } else if (fold < 1.5) {
    foldTetra(z);
  } else if (fold < 2.5) {
    if (z[0] + z[1] < 0) {
      t = z[0];
      z[0] = -z[1];
      z[1] = -t;
    }
    if (z[0] + z[2] < 0) {
      t = z[0];
      z[0] = -z[2];
      z[2] = -t;
    }
    if (z[0] - z[1] < 0) {
      t = z[0];
      z[0] = z[1];
      z[1] = t;
    }
    if (z[0] - z[2] < 0) {
      t = z[0];
      z[0] = z[2];
      z[2] = t;
    }
  } else {
    for (let j = 0; j < 3; j++) z[j] = Math.abs(z[j]);
    if (z[0] < z[1]) {
      t = z[0];
      z[0] = z[1];
      z[1] = t;
    }
    if (z[0] < z[2]) {
      t = z[0];
      z[0] = z[2];
      z[2] = t;
    }
    if (z[1] < z[2]) {
      t = z[1];
      z[1] = z[2];
      z[2] = t;
    }
  }
}

/** Circumradius of each fold's base shape (unit box, tetrahedron, octahedron, unit box). */
const baseRadius = (fold: number): number => (fold > 1.5 && fold < 2.5 ? 1 : Math.sqrt(3));

export const kifs = primitive({
  id: 'fractal.kifs',
  title: 'KIFS',
  category: 'fractals',
  doc:
    "A kaleidoscopic IFS: fold, rotate, scale about the offset, each iteration; the base shape is the fold's " +
    'polyhedron (box, tetrahedron, octahedron). A bound, Lipschitz 1.',
  source:
    'Knighty, "Kaleidoscopic (escape time) IFS" (fractalforums.com, 2010); Hvidtfeldt Christensen (Syntopia), ' +
    '"Distance Estimated 3D Fractals (III): Folding Space" (2011)',
  params: [
    { name: 'fold', type: 'enum', options: KIFS_FOLDS, default: 'menger', doc: 'Symmetry folded in every iteration' },
    { name: 'scale', type: 'float', default: 3, min: 1, max: 4, step: 0.01 },
    {
      name: 'offset',
      type: 'vec3',
      default: [1, 1, 1],
      min: -4,
      max: 4,
      step: 0.01,
      doc: 'Fixed point of the scaling',
    },
    {
      name: 'rotation',
      type: 'vec3',
      default: [0, 0, 0],
      min: -180,
      max: 180,
      step: 0.1,
      doc: 'Euler degrees (x, then y, then z) applied each iteration',
    },
    { name: 'iterations', type: 'int', default: 5, min: 0, max: 16, step: 1, doc: 'Hard cap 16' },
  ],
  lib: ['sdKifs'],
  exact: false,
  // folds and rotations are piecewise isometries and the scale is divided out again: 1-Lipschitz
  lipschitz: () => 1,
  glsl: (p, a) => `sdKifs(${p}, ${a.fold}, ${a.scale}, ${a.offset}, ${a.rotation}, ${a.iterations})`,
  cpu: (p, a) => {
    const sc = a.rotation.map((d) => polySinCos(d * DEG));
    const cs = sc.map((v) => v[1]);
    const sn = sc.map((v) => v[0]);
    const h = 0.5 * a.offset[2] * (a.scale - 1);
    let z: Vec3 = [p[0], p[1], p[2]];
    let m = 1;
    for (let i = 0; i < 16; i++) {
      if (i >= a.iterations) break;
      foldKifs(z, a.fold);
      z = [z[0], cs[0] * z[1] - sn[0] * z[2], sn[0] * z[1] + cs[0] * z[2]];
      z = [cs[1] * z[0] + sn[1] * z[2], z[1], cs[1] * z[2] - sn[1] * z[0]];
      z = [cs[2] * z[0] - sn[2] * z[1], sn[2] * z[0] + cs[2] * z[1], z[2]];
      z = [
        z[0] * a.scale - a.offset[0] * (a.scale - 1),
        z[1] * a.scale - a.offset[1] * (a.scale - 1),
        z[2] * a.scale - a.offset[2] * (a.scale - 1),
      ];
      if (a.fold > 2.5) z[2] = Math.abs(z[2] + h) - h;
      m *= a.scale;
    }
    let d: number;
    if (a.fold < 0.5 || a.fold > 2.5) {
      const q = vabs(z).map((v) => v - 1) as Vec3;
      d = length(vmax(q, 0)) + Math.min(maxComp(q), 0);
    } else if (a.fold < 1.5) {
      d = tetraPlanes(z);
    } else {
      d = (Math.abs(z[0]) + Math.abs(z[1]) + Math.abs(z[2]) - 1) / Math.sqrt(3);
    }
    return d / m;
  },
  // Undoing one iteration: |z_k| <= (|z_k+1| + K) / scale with K = (scale - 1)(|offset| + |offset.z| for menger),
  // since folds and rotations keep |z| and the menger shift moves z.z by at most |offset.z|(scale - 1). From
  // |z_N| <= the base circumradius b, induction gives |p| <= max(b, K / (scale - 1)) for scale >= 1.
  bounds: (a) => {
    const k = length(a.offset) + (a.fold > 2.5 ? Math.abs(a.offset[2]) : 0);
    return { center: [0, 0, 0], radius: Math.max(baseRadius(a.fold), k) };
  },
});
