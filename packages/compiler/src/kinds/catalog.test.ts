import { describe, expect, it } from 'vitest';
import { validateGraph } from '@sdfgraph/graph';
import { compileGraph } from '../compile.js';
import { sampleDocument } from '../sample.js';
import { glslangErrors, wrapScene } from '../../testing/glslang.js';
import { CATALOG, KINDS } from './registry.js';

describe('node catalog', () => {
  it('has unique namespaced ids and complete definitions', () => {
    for (const k of KINDS) {
      expect(k.id, k.id).toMatch(/^(sdf|fractal|op|domain|value|mat|scene)\.[a-z][A-Za-z0-9]*$/);
      expect(k.title.length, k.id).toBeGreaterThan(1);
      expect(k.doc.length, k.id).toBeGreaterThan(10);
      expect(k.source.length, k.id).toBeGreaterThan(3);
      for (const p of k.params) {
        if (p.type === 'float' || p.type === 'int') {
          expect(p.min, `${k.id}.${p.name}`).toBeLessThanOrEqual(p.default);
          expect(p.max, `${k.id}.${p.name}`).toBeGreaterThanOrEqual(p.default);
        }
      }
    }
  });

  it('caps every iteration count', () => {
    for (const k of KINDS)
      for (const p of k.params) if (p.type === 'int') expect(p.max, `${k.id}.${p.name}`).toBeLessThanOrEqual(64);
  });

  for (const kind of KINDS) {
    for (const variant of [0, 1] as const) {
      it(`${kind.id} (variant ${variant}) compiles to GLSL ES 1.00 and 3.00 that glslangValidator accepts`, () => {
        const doc = sampleDocument(kind.id, variant);
        expect(validateGraph(doc, CATALOG).ok).toBe(true);
        const r = compileGraph(doc, { target: 'snippet' });
        expect(r.diagnostics.filter((d) => d.severity === 'error')).toEqual([]);
        expect(glslangErrors(wrapScene(r.sceneCode, '100'))).toBeNull();
        expect(glslangErrors(wrapScene(r.sceneCode, '300'))).toBeNull();
        const baked = compileGraph(doc, { target: 'snippet', bake: true });
        expect(glslangErrors(wrapScene(baked.sceneCode, '300'))).toBeNull();
      });
    }
  }
});
