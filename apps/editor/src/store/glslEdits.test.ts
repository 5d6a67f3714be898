import { describe, expect, it } from 'vitest';
import { validateGraph, type GlslDefinition, type SceneDocument } from '@sdfgraph/graph';
import { CATALOG } from '@sdfgraph/compiler';
import { addGlslDefinition, setGlslBound, setGlslCode, setGlslLipschitz, STARTER_CODE } from './glslEdits';

const empty: SceneDocument = {
  format: 'sdfgraph',
  version: 2,
  nodes: [{ id: 'out', kind: 'scene.output', params: {}, position: { x: 0, y: 0 } }],
  edges: [],
  output: 'out',
};

function withGlsl(): SceneDocument {
  const r = addGlslDefinition(empty);
  if (!r.ok) throw new Error(r.reason);
  return r.doc;
}
const glslOf = (doc: SceneDocument) => (doc.definitions![0] as GlslDefinition).glsl;

describe('GLSL definition edits', () => {
  it('a new GLSL definition is a valid sphere with a fresh id, each time another', () => {
    const once = addGlslDefinition(empty);
    if (!once.ok) throw new Error(once.reason);
    expect(once.id).toBe('glslNode');
    expect(glslOf(once.doc)).toEqual({ code: STARTER_CODE, lipschitz: 1 });
    expect(validateGraph(once.doc, CATALOG).ok).toBe(true);
    const twice = addGlslDefinition(once.doc);
    expect(twice.ok && twice.id).toBe('glslNode2');
  });

  it('sets the code, cut at the format limit', () => {
    const r = setGlslCode(withGlsl(), 'glslNode', 'x'.repeat(25000));
    expect(r.ok && glslOf(r.doc).code.length).toBe(20000);
  });

  it('sets the Lipschitz bound within (0, 1000] and refuses others', () => {
    const r = setGlslLipschitz(withGlsl(), 'glslNode', 1.75);
    expect(r.ok && glslOf(r.doc).lipschitz).toBe(1.75);
    expect(setGlslLipschitz(withGlsl(), 'glslNode', 0)).toEqual({
      ok: false,
      reason: 'The Lipschitz bound must be above 0 and at most 1000.',
    });
  });

  it('adds, moves and removes the bounding sphere; refuses a radius that is not positive', () => {
    const on = setGlslBound(withGlsl(), 'glslNode', { center: [0, 1, 0], radius: 2 });
    if (!on.ok) throw new Error(on.reason);
    expect(glslOf(on.doc).bound).toEqual({ center: [0, 1, 0], radius: 2 });
    const off = setGlslBound(on.doc, 'glslNode', null);
    expect(off.ok && 'bound' in glslOf(off.doc)).toBe(false);
    expect(setGlslBound(on.doc, 'glslNode', { center: [0, 0, 0], radius: 0 }).ok).toBe(false);
  });
});
