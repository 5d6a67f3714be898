import { describe, expect, it } from 'vitest';
import { emptyScene } from '../defaultScene';
import { createThumbnailCache } from './thumbnailCache';

describe('thumbnail cache', () => {
  it('returns a stored thumbnail only for the same document', async () => {
    const data = new Map<string, unknown>();
    const storage = {
      get: async (k: string) => data.get(k),
      set: async (k: string, v: unknown) => void data.set(k, structuredClone(v)),
    };
    const doc = emptyScene();
    await createThumbnailCache(storage).put('a', doc, 'data:image/png;base64,AAAA');
    const fresh = createThumbnailCache(storage);
    expect(await fresh.get('a', doc)).toBe('data:image/png;base64,AAAA');
    expect(await fresh.get('a', { ...doc, name: 'changed' })).toBeUndefined();
    expect(await fresh.get('b', doc)).toBeUndefined();
  });
});
