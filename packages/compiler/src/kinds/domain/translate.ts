import { add, sub } from '../../math/glslMath.js';
import { domain } from '../types.js';

export const translate = domain({
  id: 'domain.translate',
  title: 'Translate',
  category: 'domain',
  doc: 'Moves its shape by an offset.',
  source: 'Quilez, "Distance functions" (iquilezles.org/articles/distfunctions), rotation/translation',
  params: [{ name: 'offset', type: 'vec3', default: [0, 0, 0], min: -1000, max: 1000, step: 0.01 }],
  lib: [],
  exact: true,
  lipschitz: () => 1,
  point: { glsl: (p, a) => `(${p} - ${a.offset})`, cpu: (p, a) => sub(p, a.offset) },
  bounds: (child, a) => (child ? { center: add(child.center, a.offset), radius: child.radius } : null),
});
