import {
  addDefinition,
  LIMITS,
  updateDefinition,
  type GlslBound,
  type GlslDefinition,
  type OpResult,
  type SceneDocument,
} from '@sdfgraph/graph';
import { freshDefinitionId } from './definitionFiles';

/**
 * Pure edits of a custom GLSL definition's body (code, Lipschitz bound, bounding sphere), on top of the graph
 * package's `updateDefinition`, and the definition a "New GLSL node" starts from. Params and shape inputs are
 * edited as for any definition (store/definitionEdits.ts).
 */

/** The body a new GLSL node starts with: a sphere of its one param, so it draws at once. */
export const STARTER_CODE = [
  'float f(vec3 p) {',
  '  // p is the point; radius is this node’s param.',
  '  return length(p) - radius;',
  '}',
].join('\n');

/** A new GLSL definition (a sphere of radius 0.5 bounded by its own sphere) with an id the scene does not use yet. */
export function newGlslDefinition(doc: SceneDocument): GlslDefinition {
  const id = freshDefinitionId(
    'glslNode',
    (doc.definitions ?? []).map((d) => d.id),
  );
  return {
    id,
    name: 'GLSL node',
    params: [{ name: 'radius', type: 'float', default: 0.5, min: 0.01, max: 2 }],
    shapes: [],
    glsl: { code: STARTER_CODE, lipschitz: 1 },
  };
}

/** Adds a new GLSL definition to the scene; returns the document and the definition's id, or why not. */
export function addGlslDefinition(
  doc: SceneDocument,
): { ok: true; doc: SceneDocument; id: string } | { ok: false; reason: string } {
  const def = newGlslDefinition(doc);
  const r = addDefinition(doc, def);
  return r.ok ? { ok: true, doc: r.doc, id: def.id } : r;
}

/** Applies `fn` to the body of GLSL definition `id`. */
function editBody(
  doc: SceneDocument,
  id: string,
  fn: (body: GlslDefinition['glsl']) => GlslDefinition['glsl'],
): OpResult {
  return updateDefinition(doc, id, (d) => {
    if (!d.glsl) return d;
    return { ...d, glsl: fn(d.glsl) };
  });
}

/** Sets the code (cut at the format's limit, so an edit never makes the file invalid). */
export function setGlslCode(doc: SceneDocument, id: string, code: string): OpResult {
  return editBody(doc, id, (b) => ({ ...b, code: code.slice(0, LIMITS.glslCodeLength) }));
}

/** Sets the declared Lipschitz bound; refuses values outside (0, maxLipschitz]. */
export function setGlslLipschitz(doc: SceneDocument, id: string, lipschitz: number): OpResult {
  if (!(lipschitz > 0 && lipschitz <= LIMITS.maxLipschitz))
    return { ok: false, reason: `The Lipschitz bound must be above 0 and at most ${LIMITS.maxLipschitz}.` };
  return editBody(doc, id, (b) => ({ ...b, lipschitz }));
}

/** Sets the bounding sphere, or removes it (`null`: unbounded); refuses a radius that is not positive. */
export function setGlslBound(doc: SceneDocument, id: string, bound: GlslBound | null): OpResult {
  if (bound && !(bound.radius > 0 && bound.center.every(Number.isFinite)))
    return { ok: false, reason: 'The bounding sphere needs a finite centre and a radius above 0.' };
  return editBody(doc, id, (b) => {
    const { bound: _old, ...rest } = b;
    return bound ? { ...rest, bound } : rest;
  });
}
