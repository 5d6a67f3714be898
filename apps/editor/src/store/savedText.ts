import {
  CURRENT_VERSION,
  LIMITS,
  loadDocument,
  parseDocument,
  serializeDocument,
  type Catalog,
  type Result,
  type SceneDocument,
} from '@sdfgraph/graph';

/**
 * The text the editor writes for a document (autosave, drafts, files, share links), and the reader
 * of that text. A file may be at most LIMITS.fileBytes; the pretty form adds indentation (a minified
 * 3.9 MB scene is 4.7 MB pretty), so a document whose pretty text is over the limit is written
 * compactly. The editor accepts a document only while its compact text fits (`sizeProblem`), so
 * whatever it writes, it and any other sdfgraph reader can open.
 */

const MB = 1024 * 1024;

/** UTF-8 bytes of `text` (what the file limit counts). */
export function textBytes(text: string): number {
  let bytes = 0;
  for (let i = 0; i < text.length; i++) {
    const c = text.charCodeAt(i);
    // A surrogate pair is one 4-byte character: 3 bytes for its first half, 1 for the second.
    bytes += c < 0x80 ? 1 : c < 0x800 ? 2 : c >= 0xdc00 && c < 0xe000 ? 1 : 3;
  }
  return bytes;
}

/** The compact text of a document: what `serializeDocument` writes, without the indentation. */
function compactText(doc: SceneDocument): string {
  return JSON.stringify({ ...doc, format: 'sdfgraph', version: CURRENT_VERSION }) + '\n';
}

/** Fits the limit for certain: a character takes at most 3 UTF-8 bytes (a pair of halves, 4). */
const surelyFits = (text: string) => text.length * 3 <= LIMITS.fileBytes;

/** The document as the editor saves it: pretty when that fits the file limit, compact otherwise. */
export function serializeForSave(doc: SceneDocument): string {
  const pretty = serializeDocument(doc);
  if (surelyFits(pretty) || textBytes(pretty) <= LIMITS.fileBytes) return pretty;
  return compactText(doc);
}

/** Why the editor cannot hold `doc` (its saved text would be over the file limit), or null. */
export function sizeProblem(doc: SceneDocument): string | null {
  // The pretty text is never shorter than the compact one, so the compact one decides.
  const compact = compactText(doc);
  if (surelyFits(compact)) return null;
  const bytes = textBytes(compact);
  if (bytes <= LIMITS.fileBytes) return null;
  const mb = (n: number) => (n / MB).toFixed(1);
  return `The scene would be ${mb(bytes)} MB, and a scene file holds at most ${mb(LIMITS.fileBytes)} MB.`;
}

/**
 * Reads text the editor saved. Earlier versions wrote every document pretty, so a scene that was
 * accepted compact may have been saved over the limit: such text is measured the way the editor
 * now writes it (compact) before it is refused. Anything else goes through `parseDocument`, exactly
 * like a file.
 */
export function parseSaved(text: string, catalog: Catalog): Result<SceneDocument> {
  const r = parseDocument(text, catalog);
  // Four times the limit bounds the memory an over-large leftover can take while it is measured.
  if (r.ok || r.errors[0]?.code !== 'too-large' || text.length > 4 * LIMITS.fileBytes) return r;
  let raw: unknown;
  try {
    raw = JSON.parse(text);
  } catch {
    return r;
  }
  const loaded = loadDocument(raw, catalog);
  if (!loaded.ok) return loaded;
  const problem = sizeProblem(loaded.value);
  return problem ? { ok: false, errors: [{ ...r.errors[0], message: problem }] } : loaded;
}
