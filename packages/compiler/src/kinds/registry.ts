import type { Catalog, KindSignature } from '@sdfgraph/graph';
import { combineKinds } from './combine/index.js';
import { domainKinds } from './domain/index.js';
import { fractalKinds } from './fractals/index.js';
import { primitiveKinds } from './primitives/index.js';
import { sceneKinds } from './scene/index.js';
import { roleInputs, type KindDef } from './types.js';
import { valueKinds } from './values/index.js';

/** Every node kind, in palette order. */
export const KINDS: readonly KindDef[] = [
  ...primitiveKinds,
  ...fractalKinds,
  ...combineKinds,
  ...domainKinds,
  ...valueKinds,
  ...sceneKinds,
];

const byId = new Map<string, KindDef>();
for (const k of KINDS) {
  if (byId.has(k.id)) throw new Error(`duplicate node kind ${k.id}`);
  byId.set(k.id, k);
}

/** Looks a kind definition up by id. */
export function getKind(id: string): KindDef | undefined {
  return byId.get(id);
}

/** The output port type of a kind. */
export function outputType(k: KindDef): KindSignature['output'] {
  if (k.role === 'value') return k.output;
  if (k.role === 'output') return null;
  return 'sdf';
}

/** The graph layer's view of a kind. */
export function signatureOf(k: KindDef): KindSignature {
  return {
    id: k.id,
    title: k.title,
    category: k.category,
    inputs: roleInputs(k.role),
    output: outputType(k),
    params: k.params,
  };
}

/** The catalog the format validator and graph operations use. */
export const CATALOG: Catalog = new Map(KINDS.map((k) => [k.id, signatureOf(k)]));
