import { deflateSync, Inflate, strToU8 } from 'fflate';
import { serializeForSave } from './savedText';
import { LIMITS, parseDocument, type Catalog, type Diagnostic, type Result, type SceneDocument } from '@sdfgraph/graph';

/** The URL hash prefix that carries a shared scene: `#scene=<base64url of deflated JSON>`. */
export const SHARE_PREFIX = '#scene=';

/** The most decompressed bytes a share link may expand to (a decompression-bomb guard). */
export const MAX_SHARED_BYTES = LIMITS.fileBytes;
/**
 * Longest hash accepted before even trying to decode it: half of Chrome's 2 MB URL limit, and over
 * twice the base64 of a 4 MB scene deflated the usual 5 to 10 times.
 */
export const MAX_HASH_CHARS = 1024 * 1024;

/** Encodes bytes as base64url without padding. */
export function toBase64Url(bytes: Uint8Array): string {
  let bin = '';
  for (let i = 0; i < bytes.length; i += 0x8000) bin += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(bin).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

/** Decodes base64url (padding optional); null when the text is not base64url. */
export function fromBase64Url(text: string): Uint8Array | null {
  if (!/^[A-Za-z0-9_-]*$/.test(text)) return null;
  const b64 = text.replace(/-/g, '+').replace(/_/g, '/') + '='.repeat((4 - (text.length % 4)) % 4);
  try {
    const bin = atob(b64);
    const out = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
    return out;
  } catch {
    return null;
  }
}

/**
 * Inflates `data`, stopping as soon as the output passes `limit` bytes. Input goes in small slices
 * so a bomb is caught after at most about a megabyte of output beyond the limit, never gigabytes.
 */
export function inflateLimited(data: Uint8Array, limit: number): Uint8Array | 'too-large' | 'corrupt' {
  const chunks: Uint8Array[] = [];
  let total = 0;
  let over = false;
  const inflater = new Inflate((chunk) => {
    total += chunk.length;
    if (total > limit) over = true;
    else chunks.push(chunk);
  });
  try {
    const slice = 1024;
    for (let i = 0; i < data.length && !over; i += slice)
      inflater.push(data.subarray(i, i + slice), i + slice >= data.length);
  } catch {
    return over ? 'too-large' : 'corrupt';
  }
  if (over) return 'too-large';
  const out = new Uint8Array(total);
  let at = 0;
  for (const c of chunks) {
    out.set(c, at);
    at += c.length;
  }
  return out;
}

/** Builds the hash part of a share link for a document. */
export function encodeShareHash(doc: SceneDocument): string {
  return SHARE_PREFIX + toBase64Url(deflateSync(strToU8(serializeForSave(doc)), { level: 9 }));
}

const fail = (message: string): Result<never> => ({
  ok: false,
  errors: [{ severity: 'error', code: 'bad-link', path: '(link)', message } satisfies Diagnostic],
});

/**
 * Reads a shared scene from a URL hash. Returns null when the hash carries no scene, otherwise the
 * parsed document or every problem found (through parseDocument, like any imported file).
 */
export function decodeShareHash(hash: string, catalog: Catalog): Result<SceneDocument> | null {
  if (!hash.startsWith(SHARE_PREFIX)) return null;
  const payload = hash.slice(SHARE_PREFIX.length);
  if (payload.length > MAX_HASH_CHARS) {
    return fail(
      `The share link is too long (${payload.length.toLocaleString('en')} characters; a scene link has at most ` +
        `${MAX_HASH_CHARS.toLocaleString('en')}); it was not opened.`,
    );
  }
  const bytes = fromBase64Url(payload);
  if (!bytes) return fail('The share link is damaged (it is not valid base64url).');
  const inflated = inflateLimited(bytes, MAX_SHARED_BYTES);
  if (inflated === 'too-large')
    return fail(`The share link expands to more than ${MAX_SHARED_BYTES / 1024 / 1024} MB; it was not opened.`);
  if (inflated === 'corrupt') return fail('The share link is damaged (its data does not decompress).');
  if (inflated.length === 0) return fail('The share link is empty: it holds no scene after "#scene=".');
  try {
    return parseDocument(inflated, catalog);
  } catch {
    return fail('The share link is damaged.');
  }
}
