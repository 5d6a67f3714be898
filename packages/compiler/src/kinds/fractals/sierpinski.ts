import type { Vec3 } from '@sdfgraph/graph';
import { primitive } from '../types.js';
import { foldTetra, tetraPlanes } from './tetra.js';

export const sierpinski = primitive({
  id: 'fractal.sierpinski',
  title: 'Sierpinski Tetrahedron',
  category: 'fractals',
  doc: 'The Sierpinski tetrahedron by folding (vertices at ±size); iterations 0 is the tetrahedron. A bound, Lipschitz 1.',
  source:
    'Hvidtfeldt Christensen (Syntopia), "Distance Estimated 3D Fractals (III): Folding Space" (blog.hvidtfeldts.net, 2011), after Knighty',
  params: [
    { name: 'iterations', type: 'int', default: 8, min: 0, max: 16, step: 1, doc: 'Fold levels (hard cap 16)' },
    {
      name: 'scale',
      type: 'float',
      default: 2,
      min: 1,
      max: 4,
      step: 0.01,
      doc: '2 is the classic gasket; below 2 the copies overlap',
    },
    { name: 'size', type: 'float', default: 1, min: 0.001, max: 100, step: 0.01, doc: 'Vertex coordinate magnitude' },
  ],
  lib: ['sdSierpinski'],
  exact: false,
  // folds are piecewise isometries and the scale is divided out again: 1-Lipschitz
  lipschitz: () => 1,
  glsl: (p, a) => `sdSierpinski(${p}, ${a.iterations}, ${a.scale}, ${a.size})`,
  cpu: (p, a) => {
    const z: Vec3 = [p[0] / a.size, p[1] / a.size, p[2] / a.size];
    let m = 1;
    for (let i = 0; i < 16; i++) {
      if (i >= a.iterations) break;
      foldTetra(z);
      for (let j = 0; j < 3; j++) z[j] = z[j] * a.scale - (a.scale - 1);
      m *= a.scale;
    }
    return (tetraPlanes(z) / m) * a.size;
  },
  // for scale >= 1 each inverse step is a contraction towards a vertex, so the set stays in the tetrahedron
  bounds: (a) => ({ center: [0, 0, 0], radius: a.size * Math.sqrt(3) }),
});
