import { describe, expect, it } from 'vitest';
import { deflateSync } from 'fflate';
import { CATALOG } from '@sdfgraph/compiler';
import { defaultScene } from '../defaultScene';
import {
  decodeShareHash,
  encodeShareHash,
  fromBase64Url,
  inflateLimited,
  MAX_HASH_CHARS,
  SHARE_PREFIX,
  toBase64Url,
} from './share';

describe('share links', () => {
  it('round-trips a scene through the URL hash', () => {
    const doc = defaultScene(CATALOG);
    const hash = encodeShareHash(doc);
    expect(hash.startsWith(SHARE_PREFIX)).toBe(true);
    expect(hash).toMatch(/^#scene=[A-Za-z0-9_-]+$/);
    const back = decodeShareHash(hash, CATALOG);
    expect(back?.ok && back.value).toEqual(doc);
  });

  it('ignores hashes without a scene', () => {
    expect(decodeShareHash('', CATALOG)).toBeNull();
    expect(decodeShareHash('#other', CATALOG)).toBeNull();
  });

  it('base64url round-trips every byte value', () => {
    const bytes = new Uint8Array(256).map((_, i) => i);
    expect(fromBase64Url(toBase64Url(bytes))).toEqual(bytes);
    expect(fromBase64Url('not base64!')).toBeNull();
  });

  it('stops a decompression bomb at the limit', () => {
    const bomb = deflateSync(new Uint8Array(64 * 1024 * 1024));
    expect(bomb.length).toBeLessThan(200_000);
    expect(inflateLimited(bomb, 4 * 1024 * 1024)).toBe('too-large');
    const r = decodeShareHash(SHARE_PREFIX + toBase64Url(bomb), CATALOG);
    expect(r?.ok).toBe(false);
    expect(!r!.ok && r!.errors[0].message).toMatch(/expands to more than/);
  });

  it('refuses an over-long hash before decoding it', () => {
    const r = decodeShareHash(SHARE_PREFIX + 'A'.repeat(MAX_HASH_CHARS + 1), CATALOG);
    expect(r?.ok).toBe(false);
    expect(!r!.ok && r!.errors[0].message).toMatch(/too long \(1,048,577 characters/);
  });

  it('names the share link, not a file, when the link holds nothing', () => {
    for (const hash of [SHARE_PREFIX, SHARE_PREFIX + toBase64Url(deflateSync(new Uint8Array(0)))]) {
      const r = decodeShareHash(hash, CATALOG);
      expect(!r!.ok && r!.errors).toEqual([
        {
          severity: 'error',
          code: 'bad-link',
          path: '(link)',
          message: 'The share link is empty: it holds no scene after "#scene=".',
        },
      ]);
    }
  });

  it('reports damaged and invalid links with every problem', () => {
    const damaged = decodeShareHash(SHARE_PREFIX + 'AAAA', CATALOG);
    expect(damaged?.ok).toBe(false);
    const invalid = decodeShareHash(
      SHARE_PREFIX +
        toBase64Url(deflateSync(new TextEncoder().encode('{"format":"sdfgraph","version":1,"nodes":[],"edges":[]}'))),
      CATALOG,
    );
    expect(invalid?.ok).toBe(false);
    expect(!invalid!.ok && invalid!.errors.length).toBeGreaterThan(0);
  });
});
