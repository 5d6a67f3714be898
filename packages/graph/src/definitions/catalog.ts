import { LIMITS } from '../limits.js';
import { OUTPUT_KIND, type Catalog, type KindSignature, type ParamSpec } from '../signature.js';
import type { PortType, SceneDocument } from '../types.js';
import {
  DEFINITION_OUTPUT_KIND,
  definitionKind,
  PARAM_KIND,
  SHAPE_KIND,
  type Definition,
  type DefinitionParam,
} from './types.js';

/** The category of instance kinds and of the inner kinds of definition graphs (palette section "custom"). */
export const CUSTOM_CATEGORY = 'custom';

/** A definition param as the validator and inspector read params: float ranges default to the number limits. */
export function definitionParamSpec(p: DefinitionParam): ParamSpec {
  const doc = p.doc !== undefined ? { doc: p.doc } : {};
  switch (p.type) {
    case 'float':
      return {
        name: p.name,
        type: 'float',
        default: p.default,
        min: p.min ?? -LIMITS.maxAbsNumber,
        max: p.max ?? LIMITS.maxAbsNumber,
        ...doc,
      };
    case 'vec3':
      return {
        name: p.name,
        type: 'vec3',
        default: [...p.default],
        ...(p.min !== undefined ? { min: p.min } : {}),
        ...(p.max !== undefined ? { max: p.max } : {}),
        ...doc,
      };
    case 'color':
      return { name: p.name, type: 'color', default: [...p.default], ...doc };
  }
}

/**
 * The signature of instances of `def` (kind `def.<id>`): one sdf input per shape name, the definition's
 * params (each also a drivable input port, as for built-in kinds), and an sdf output.
 *
 * @example
 * definitionSignature(def).inputs; // [{ name: 'a', type: 'sdf' }] for shapes ["a"]
 */
export function definitionSignature(def: Definition): KindSignature {
  return {
    id: definitionKind(def.id),
    title: def.name,
    category: CUSTOM_CATEGORY,
    inputs: def.shapes.map((name) => ({ name, type: 'sdf' as const })),
    output: 'sdf',
    params: def.params.map(definitionParamSpec),
  };
}

/**
 * The catalog for a document's top-level graph: `base` (the built-in kinds) plus one instance kind per
 * definition. Returns `base` itself when the document has no definitions.
 */
export function documentCatalog(base: Catalog, doc: Pick<SceneDocument, 'definitions'>): Catalog {
  const defs = doc.definitions ?? [];
  if (defs.length === 0) return base;
  const out = new Map(base);
  for (const def of defs) out.set(definitionKind(def.id), definitionSignature(def));
  return out;
}

/**
 * The catalog for the graph inside definition `def`: the document catalog without the scene output, plus
 * `def.output`, and `def.param` / `def.shape` when the definition declares params / shapes (their `name`
 * param is an enum of the declared names; `def.param` outputs the type of the param it names, see
 * `nodeOutputType`).
 */
export function definitionCatalog(base: Catalog, doc: Pick<SceneDocument, 'definitions'>, def: Definition): Catalog {
  return innerCatalog(documentCatalog(base, doc), def);
}

/** `definitionCatalog` from an already built document catalog (validation checks 200 graphs with one). */
export function innerCatalog(docCatalog: Catalog, def: Definition): Catalog {
  const out = new Map(docCatalog);
  out.delete(OUTPUT_KIND);
  if (def.params.length > 0) {
    const names = def.params.map((p) => p.name);
    const types: Record<string, PortType> = {};
    for (const p of def.params) types[p.name] = p.type;
    out.set(PARAM_KIND, {
      id: PARAM_KIND,
      title: 'Param',
      category: CUSTOM_CATEGORY,
      inputs: [],
      output: def.params[0].type,
      params: [{ name: 'name', type: 'enum', options: names, default: names[0] }],
      outputFrom: { param: 'name', types },
    });
  }
  if (def.shapes.length > 0) {
    out.set(SHAPE_KIND, {
      id: SHAPE_KIND,
      title: 'Shape Input',
      category: CUSTOM_CATEGORY,
      inputs: [],
      output: 'sdf',
      params: [{ name: 'name', type: 'enum', options: [...def.shapes], default: def.shapes[0] }],
    });
  }
  out.set(DEFINITION_OUTPUT_KIND, {
    id: DEFINITION_OUTPUT_KIND,
    title: 'Definition Output',
    category: CUSTOM_CATEGORY,
    inputs: [{ name: 'shape', type: 'sdf' }],
    output: null,
    params: [],
  });
  return out;
}
