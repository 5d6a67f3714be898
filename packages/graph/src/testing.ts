import type { Catalog, KindSignature } from './signature.js';

/** A small catalog for the graph package's own tests (the real one lives in the compiler). */
export function testCatalog(): Catalog {
  const kinds: KindSignature[] = [
    {
      id: 'sdf.sphere',
      title: 'Sphere',
      category: 'primitives',
      inputs: [],
      output: 'sdf',
      params: [{ name: 'radius', type: 'float', default: 1, min: 0.001, max: 100 }],
    },
    {
      id: 'sdf.box',
      title: 'Box',
      category: 'primitives',
      inputs: [],
      output: 'sdf',
      params: [{ name: 'size', type: 'vec3', default: [1, 1, 1], min: 0.001, max: 100 }],
    },
    {
      id: 'op.union',
      title: 'Union',
      category: 'combine',
      inputs: [
        { name: 'a', type: 'sdf' },
        { name: 'b', type: 'sdf' },
      ],
      output: 'sdf',
      params: [],
    },
    {
      id: 'op.unionN',
      title: 'Union (many)',
      category: 'combine',
      inputs: [{ name: 'shapes', type: 'sdf', variadic: true }],
      output: 'sdf',
      params: [],
    },
    {
      id: 'fractal.menger',
      title: 'Menger Sponge',
      category: 'fractals',
      inputs: [],
      output: 'sdf',
      params: [
        { name: 'iterations', type: 'int', default: 4, min: 0, max: 8 },
        { name: 'mode', type: 'enum', options: ['a', 'b'], default: 'a' },
        { name: 'flag', type: 'bool', default: false },
      ],
    },
    {
      id: 'value.number',
      title: 'Number',
      category: 'values',
      inputs: [],
      output: 'float',
      params: [{ name: 'value', type: 'float', default: 1, min: -1000, max: 1000 }],
    },
    {
      id: 'value.vec3',
      title: 'Vec3',
      category: 'values',
      inputs: [],
      output: 'vec3',
      params: [{ name: 'x', type: 'float', default: 0, min: -1000, max: 1000 }],
    },
    {
      id: 'scene.output',
      title: 'Scene Output',
      category: 'output',
      inputs: [{ name: 'shape', type: 'sdf' }],
      output: null,
      params: [],
    },
  ];
  return new Map(kinds.map((k) => [k.id, k]));
}
