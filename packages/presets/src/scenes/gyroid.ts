import { documentCatalog, type GlslDefinition, type SceneDocument } from '@sdfgraph/graph';
import { CATALOG } from '@sdfgraph/compiler';
import { ground, SceneBuilder } from '../builder.js';

/**
 * A gyroid sheet written as GLSL: |sin x cos y + sin y cos z + sin z cos x| = thickness (Schoen's gyroid,
 * 1970, in its usual trigonometric approximation), scaled to `cells` periods per 2 pi units. Its gradient is
 * at most sqrt(3) (the maximum of |grad g| over a period), so the declared Lipschitz bound is 1.75 and the
 * march stays safe; it fills all space, so it declares no bound (the sphere it is intersected with has one).
 */
function gyroidDefinition(): GlslDefinition {
  return {
    id: 'gyroid',
    name: 'Gyroid',
    doc: 'A gyroid sheet (triply periodic minimal surface) written in GLSL.',
    params: [
      { name: 'cells', type: 'float', default: 4, min: 0.5, max: 20 },
      { name: 'thickness', type: 'float', default: 0.2, min: 0.01, max: 1 },
      { name: 'drift', type: 'vec3', default: [0, 0, 0] },
    ],
    shapes: [],
    glsl: {
      code: [
        'float f(vec3 p) {',
        '  vec3 q = (p + drift) * cells;',
        '  float g = dot(sin(q), cos(q.yzx));',
        '  return (abs(g) - thickness) / cells;',
        '}',
      ].join('\n'),
      lipschitz: 1.75,
    },
  };
}

/** A ball cut from a gyroid sheet (a custom GLSL node intersected with a sphere), on a ground plane. */
export function gyroidBall(): SceneDocument {
  const def = gyroidDefinition();
  const b = new SceneBuilder('Gyroid ball', documentCatalog(CATALOG, { definitions: [def] }));
  const gyroid = b.node('def.gyroid', { cells: 5, thickness: 0.25, drift: [0.1, 0.2, 0] });
  const ball = b.node('sdf.sphere', { radius: 1 });
  const cut = b.combine('op.smoothIntersection', { k: 0.04 }, gyroid, ball);
  const coloured = b.wrap('mat.material', { color: [0.95, 0.55, 0.2], roughness: 0.4, reflectivity: 0.1 }, cut);
  const placed = b.wrap('domain.translate', { offset: [0, 1.05, 0] }, coloured);
  const doc = b.build(b.union(ground(b), placed), { eye: [2.2, 2.3, 3.2], target: [0, 0.95, 0], fov: 42 });
  return { ...doc, version: 2, definitions: [def] };
}
