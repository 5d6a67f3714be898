import { LIMITS, MAX_CONTAINERS } from './limits.js';
import { CURRENT_VERSION, migrateDocument } from './migrate.js';
import { appendPath } from './path.js';
import type { Catalog } from './signature.js';
import type { Diagnostic, Result, SceneDocument } from './types.js';
import { unreadable, validateGraph } from './validate.js';

const fail = (code: string, path: string, message: string): Result<never> => ({
  ok: false,
  errors: [{ severity: 'error', code, path, message }],
});

/**
 * Reads a scene file: size limit (in UTF-8 bytes, checked before anything else), strict UTF-8, an
 * optional byte order mark, JSON, version check and migration, then validation.
 * Never throws on bad input; every problem comes back as a diagnostic.
 */
export function parseDocument(input: string | Uint8Array, catalog: Catalog): Result<SceneDocument> {
  let text: string;
  if (typeof input === 'string') {
    if (utf8Length(input, LIMITS.fileBytes) > LIMITS.fileBytes)
      return fail('too-large', '(file)', `The file is larger than ${LIMITS.fileBytes / 1024 / 1024} MB.`);
    // TextDecoder drops a byte order mark from bytes; text read by other means may still start with one.
    text = input.charCodeAt(0) === 0xfeff ? input.slice(1) : input;
  } else {
    if (input.byteLength > LIMITS.fileBytes)
      return fail('too-large', '(file)', `The file is larger than ${LIMITS.fileBytes / 1024 / 1024} MB.`);
    try {
      text = new TextDecoder('utf-8', { fatal: true }).decode(input);
    } catch {
      return fail('bad-encoding', '(file)', 'The file is not valid UTF-8 text.');
    }
  }
  if (holdsMoreContainers(text, MAX_CONTAINERS)) {
    return fail(
      'too-complex',
      '(file)',
      `The file holds more than ${MAX_CONTAINERS} lists and objects, more than any valid scene can hold.`,
    );
  }
  let raw: unknown;
  try {
    raw = JSON.parse(text);
  } catch (e) {
    return fail('bad-json', '(file)', `The file is not valid JSON: ${printable((e as Error).message)}.`);
  }
  return loadValue(raw, catalog, true);
}

/**
 * Whether `text` opens more than `limit` lists and objects (brackets outside strings), counted in one
 * pass that stops at the limit. Text of at most two characters per allowed container cannot exceed it, so
 * ordinary files skip the pass. Malformed text is left to JSON.parse to report.
 */
function holdsMoreContainers(text: string, limit: number): boolean {
  if (text.length <= 2 * limit) return false;
  let count = 0;
  let inString = false;
  for (let i = 0; i < text.length; i++) {
    const c = text.charCodeAt(i);
    if (inString) {
      if (c === 0x5c)
        i++; // a backslash escapes the next character, a quote included
      else if (c === 0x22) inString = false;
    } else if (c === 0x22) {
      inString = true;
    } else if ((c === 0x7b || c === 0x5b) && ++count > limit) {
      return true;
    }
  }
  return false;
}

/** The engine's JSON error quotes the file: escape its newlines, control characters and byte order marks. */
const printable = (message: string): string =>
  message.replace(
    // eslint-disable-next-line no-control-regex -- control characters are what gets escaped
    /[\u0000-\u001f\u007f-\u009f\u2028\u2029\ufeff]/g,
    (c) => `\\u${c.charCodeAt(0).toString(16).padStart(4, '0')}`,
  );

/** The UTF-8 size of `text`, counted only as far as `limit` (a string of n code units takes n to 3n bytes). */
function utf8Length(text: string, limit: number): number {
  if (text.length > limit) return text.length;
  if (text.length * 3 <= limit) return text.length;
  let bytes = 0;
  for (let i = 0; i < text.length && bytes <= limit; i++) {
    const c = text.charCodeAt(i);
    // A surrogate pair is one 4-byte character: 3 bytes for its first half, 1 for the second.
    bytes += c < 0x80 ? 1 : c < 0x800 ? 2 : c >= 0xdc00 && c < 0xe000 ? 1 : 3;
  }
  return bytes;
}

/** Validates an already-parsed value as a scene document, migrating older versions first. */
export function loadDocument(raw: unknown, catalog: Catalog): Result<SceneDocument> {
  return loadValue(raw, catalog, false);
}

/** loadDocument; `tree` when the value is fresh from JSON.parse (no object in it is shared). */
function loadValue(raw: unknown, catalog: Catalog, tree: boolean): Result<SceneDocument> {
  if (raw === null || typeof raw !== 'object' || Array.isArray(raw))
    return fail('not-object', '(document)', 'A scene file must hold a JSON object.');
  let migrated: ReturnType<typeof migrateDocument>;
  try {
    // Over-long lists fail validation at once; walking all of their keys first would take seconds.
    const refused =
      tooLong(raw, 'nodes', LIMITS.nodes) ||
      tooLong(raw, 'edges', LIMITS.edges) ||
      tooLong(raw, 'definitions', LIMITS.definitions);
    const forbidden = refused ? null : findForbiddenKey(raw, tree);
    if (forbidden) return fail('forbidden-key', forbidden, `The key at ${forbidden} is not allowed in a scene file.`);
    const obj = raw as Record<string, unknown>;
    if (obj.format !== 'sdfgraph')
      return fail('not-sdfgraph', 'format', 'This is not an sdfgraph scene (the "format" field must be "sdfgraph").');
    migrated = migrateDocument(obj);
  } catch (e) {
    return unreadable(e);
  }
  if (!migrated.ok) return { ok: false, errors: [migrated.error] };
  return validateGraph(migrated.doc, catalog);
}

const tooLong = (raw: object, key: string, limit: number): boolean => {
  const list = (raw as Record<string, unknown>)[key];
  return Array.isArray(list) && list.length > limit;
};

/** Writes a document as stable, pretty JSON (two-space indent, trailing newline). */
export function serializeDocument(doc: SceneDocument): string {
  return JSON.stringify({ ...doc, format: 'sdfgraph', version: CURRENT_VERSION }, null, 2) + '\n';
}

/** Formats diagnostics one per line, as the CLI prints them. */
export function formatDiagnostics(diags: readonly Diagnostic[]): string {
  return diags.map((d) => `${d.severity}: ${d.path}: ${d.message}`).join('\n');
}

const FORBIDDEN_KEYS = new Set(['__proto__', 'constructor', 'prototype']);
/** Most objects one walk visits: a value built in code may hold far more than a 4 MB file can. */
const MAX_VISITS = 2_000_000;

/**
 * Finds a prototype-polluting key anywhere in a parsed value and returns its path. The walk is
 * iterative (deep nesting cannot overflow) and keeps only objects on its stack; the path is worked
 * out only for a key found, since a 4 MB file of one array holds two million elements and a path
 * string for each took seconds and hundreds of megabytes. `tree` says the value came from
 * JSON.parse, which never shares an object; a value built in code may share objects or loop back,
 * so then each object is visited once.
 */
function findForbiddenKey(root: unknown, tree: boolean): string | null {
  const holder = forbiddenKeyHolder(root, tree ? null : new Set());
  return holder ? pathTo(root, holder) : null;
}

/** The first object found that has a forbidden key of its own, or null. */
function forbiddenKeyHolder(root: unknown, seen: Set<object> | null): object | null {
  const stack: unknown[] = [root];
  let visits = 0;
  const fresh = (value: object): boolean => {
    if (seen?.has(value)) return false;
    seen?.add(value);
    visits++;
    return true;
  };
  /** Reads an object's own keys (as Object.keys lists them), stacking its object values; true at a forbidden key. */
  const holdsForbidden = (value: object): boolean => {
    for (const key in value) {
      if (!Object.hasOwn(value, key)) continue;
      if (FORBIDDEN_KEYS.has(key)) return true;
      const child = (value as Record<string, unknown>)[key];
      if (typeof child === 'object' && child !== null) stack.push(child);
    }
    return false;
  };
  while (stack.length > 0 && visits < MAX_VISITS) {
    const value = stack.pop();
    if (typeof value !== 'object' || value === null || !fresh(value)) continue;
    if (!Array.isArray(value)) {
      if (holdsForbidden(value)) return value;
    } else if (isDenseArray(value)) {
      for (let i = 0; i < value.length; i++) {
        const child = value[i];
        if (typeof child !== 'object' || child === null) continue;
        // An object in a list is read where it is found rather than stacked: a 4 MB list of a million
        // small objects would otherwise pass them all through the stack, most of the walk's time.
        if (Array.isArray(child)) stack.push(child);
        else if (fresh(child) && holdsForbidden(child)) return child;
      }
    } else {
      for (const key of Object.keys(value)) stack.push((value as unknown as Record<string, unknown>)[key]);
    }
  }
  return null;
}

/**
 * An array read by index (Object.keys would make a string per element). One longer than a file can
 * hold is built in code and may be sparse (length 10^9), so only its own keys are read.
 */
const isDenseArray = (value: object): value is unknown[] => Array.isArray(value) && value.length <= LIMITS.fileBytes;

/** An object on the path search's stack, and how it was reached. */
interface Visit {
  value: object;
  parent: Visit | null;
  key: string | number;
}

/** The JSON path of the forbidden key of `holder`, found again from `root` with each object's parent kept. */
function pathTo(root: unknown, holder: object): string {
  const seen = new Set<object>();
  const stack: Visit[] = [{ value: root as object, parent: null, key: '' }];
  while (stack.length > 0) {
    const visit = stack.pop()!;
    const { value } = visit;
    if (value === null || typeof value !== 'object' || seen.has(value)) continue;
    seen.add(value);
    if (value === holder) {
      const segments: (string | number)[] = [Object.keys(holder).find((k) => FORBIDDEN_KEYS.has(k))!];
      for (let v: Visit | null = visit; v?.parent; v = v.parent) segments.push(v.key);
      return segments.reverse().reduce<string>((path, segment) => appendPath(path, segment), '');
    }
    const record = value as Record<string | number, unknown>;
    if (isDenseArray(value))
      for (let i = 0; i < value.length; i++) stack.push({ value: value[i] as object, parent: visit, key: i });
    else
      for (const key of Object.keys(value))
        stack.push({ value: record[key] as object, parent: visit, key: Array.isArray(value) ? Number(key) : key });
  }
  return '(document)';
}
