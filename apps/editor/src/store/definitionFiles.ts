import { CATALOG } from '@sdfgraph/compiler';
import {
  CURRENT_VERSION,
  definitionIdOf,
  definitionKind,
  formatDiagnostics,
  LIMITS,
  loadDocument,
  RESERVED_DEFINITION_IDS,
  type Definition,
  type SceneDocument,
} from '@sdfgraph/graph';
import { emptyScene } from '../defaultScene';

/**
 * Definitions as they travel outside a scene (the personal library, a definition file): one definition
 * with the definitions it uses, dependencies first, so that the bundle alone is valid.
 */
export interface DefinitionBundle {
  /** The definition the bundle is about (its id). */
  main: string;
  /** `main` and every definition it uses, directly or through others; dependencies first. */
  definitions: Definition[];
}

/** The `format` field of a definition file. */
export const DEFINITION_FILE_FORMAT = 'sdfgraph-definition';

/** The ids of the definitions `def`'s graph holds instances of. */
function usedIds(def: Definition): string[] {
  const ids = (def.graph?.nodes ?? []).map((n) => definitionIdOf(n.kind)).filter((id): id is string => !!id);
  return [...new Set(ids)];
}

/** Definition `id` of `doc` with everything it uses, dependencies first (null when there is no such definition). */
export function bundleOf(doc: Pick<SceneDocument, 'definitions'>, id: string): DefinitionBundle | null {
  const byId = new Map((doc.definitions ?? []).map((d) => [d.id, d]));
  if (!byId.has(id)) return null;
  const out: Definition[] = [];
  const seen = new Set<string>();
  const visit = (d: Definition) => {
    if (seen.has(d.id)) return;
    seen.add(d.id);
    for (const u of usedIds(d)) {
      const dep = byId.get(u);
      if (dep) visit(dep);
    }
    out.push(d);
  };
  visit(byId.get(id)!);
  return { main: id, definitions: structuredClone(out) };
}

/** A definition id made from a title ("Chain link" -> "chainLink"), not in `taken` and not reserved. */
export function freshDefinitionId(name: string, taken: Iterable<string>): string {
  const used = new Set([...taken, ...RESERVED_DEFINITION_IDS]);
  const words = name
    .normalize('NFKD')
    .replace(/[^A-Za-z0-9]+/g, ' ')
    .trim()
    .split(' ')
    .filter(Boolean);
  let base = words
    .map((w, i) => (i === 0 ? w[0].toLowerCase() + w.slice(1) : w[0].toUpperCase() + w.slice(1)))
    .join('');
  if (!/^[A-Za-z]/.test(base)) base = `def${base}`;
  base = base.slice(0, LIMITS.definitionIdLength - 4);
  for (let i = 1; ; i++) {
    const id = i === 1 ? base : `${base}${i}`;
    if (!used.has(id)) return id;
  }
}

/**
 * Adds a bundle's definitions to `doc`. A definition already there with the same content is reused; one
 * whose id is taken by a different definition comes in under a fresh id (its users' instance kinds
 * renamed with it). Returns the new document and the id `bundle.main` has in it.
 */
export function mergeBundle(
  doc: SceneDocument,
  bundle: DefinitionBundle,
): { doc: SceneDocument; main: string; renamed: ReadonlyMap<string, string> } {
  const existing = new Map((doc.definitions ?? []).map((d) => [d.id, d]));
  const renamed = new Map<string, string>();
  const added: Definition[] = [];
  for (const incoming of bundle.definitions) {
    // Instances of earlier bundle definitions follow their renames.
    const def = renameKinds(incoming, renamed);
    const same = existing.get(def.id);
    if (same && JSON.stringify(same) === JSON.stringify(def)) continue;
    if (same) {
      const id = freshDefinitionId(def.id, [...existing.keys()]);
      renamed.set(def.id, id);
      const moved = { ...def, id };
      existing.set(id, moved);
      added.push(moved);
    } else {
      existing.set(def.id, def);
      added.push(def);
    }
  }
  const next = added.length ? { ...doc, definitions: [...(doc.definitions ?? []), ...added] } : doc;
  return { doc: next, main: renamed.get(bundle.main) ?? bundle.main, renamed };
}

function renameKinds(def: Definition, renamed: ReadonlyMap<string, string>): Definition {
  if (!def.graph || renamed.size === 0) return def;
  const nodes = def.graph.nodes.map((n) => {
    const id = definitionIdOf(n.kind);
    const to = id ? renamed.get(id) : undefined;
    return to ? { ...n, kind: definitionKind(to) } : n;
  });
  return { ...def, graph: { ...def.graph, nodes } };
}

/** The text of a definition file for `bundle`. */
export function definitionFileText(bundle: DefinitionBundle): string {
  const file = { format: DEFINITION_FILE_FORMAT, version: CURRENT_VERSION, ...bundle };
  return JSON.stringify(file, null, 2) + '\n';
}

/**
 * Reads a definition file (or a scene file: its definitions are offered one bundle per definition that
 * no other uses). The definitions are checked by the scene format's own validator, so a bad file gets
 * its messages with paths such as `definitions[0].graph.nodes[2].params.radius`, prefixed by the file name.
 */
export function parseDefinitionFile(
  text: string,
  fileName: string,
): { ok: true; bundle: DefinitionBundle } | { ok: false; message: string } {
  const fail = (why: string) => ({ ok: false as const, message: `${fileName}: ${why}` });
  if (text.length > LIMITS.fileBytes) return fail(`the file is larger than ${LIMITS.fileBytes / 1024 / 1024} MB.`);
  let raw: unknown;
  try {
    raw = JSON.parse(text);
  } catch (e) {
    return fail(`not JSON (${(e as Error).message}).`);
  }
  const obj = (raw && typeof raw === 'object' ? raw : {}) as Record<string, unknown>;
  if (obj.format !== DEFINITION_FILE_FORMAT && obj.format !== 'sdfgraph')
    return fail(`not a definition file: "format" must be "${DEFINITION_FILE_FORMAT}".`);
  if (!Array.isArray(obj.definitions) || obj.definitions.length === 0) return fail('the file holds no "definitions".');
  const r = loadDefinitions(obj.definitions, obj.version);
  if (!r.ok) return fail(r.message);
  const definitions = r.definitions;
  const main = typeof obj.main === 'string' ? obj.main : definitions[definitions.length - 1].id;
  const bundle = bundleOf({ definitions }, main);
  if (!bundle) return fail(`"main" names "${main}", which is not one of its definitions.`);
  return { ok: true, bundle };
}

/**
 * Checks definitions from outside the editor (a file, the clipboard) with the scene format's own
 * validator, as a scene holding just them; the message lists the first problems with their paths.
 */
export function loadDefinitions(
  raw: unknown,
  version: unknown = CURRENT_VERSION,
): { ok: true; definitions: Definition[] } | { ok: false; message: string } {
  const scene = { ...emptyScene(), version: typeof version === 'number' ? version : CURRENT_VERSION, definitions: raw };
  const r = loadDocument(scene, CATALOG);
  return r.ok
    ? { ok: true, definitions: r.value.definitions ?? [] }
    : { ok: false, message: formatDiagnostics(r.errors.slice(0, 3)) };
}
