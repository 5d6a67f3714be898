import { serializeDocument, type SceneDocument } from '@sdfgraph/graph';
import type { AsyncStorage } from '../store/autosave';

/** Preset thumbnails kept in IndexedDB, each tagged with a hash of the document it shows. */
export interface ThumbnailCache {
  /** The stored thumbnail for `id` if it was made from this very document. */
  get(id: string, doc: SceneDocument): Promise<string | undefined>;
  put(id: string, doc: SceneDocument, dataUrl: string): Promise<void>;
}

export const THUMBNAIL_KEY = 'sdfgraph:thumbnails';

/** FNV-1a over the serialized document: a changed preset gets a new thumbnail. */
export function documentHash(doc: SceneDocument): string {
  const text = serializeDocument(doc);
  let h = 2166136261;
  for (let i = 0; i < text.length; i++) h = Math.imul(h ^ text.charCodeAt(i), 16777619);
  return (h >>> 0).toString(36) + text.length.toString(36);
}

type Stored = Record<string, { hash: string; url: string }>;

export function createThumbnailCache(storage: AsyncStorage, key = THUMBNAIL_KEY): ThumbnailCache {
  let loaded: Promise<Stored> | null = null;
  const load = () =>
    (loaded ??= storage.get(key).then(
      (v): Stored => (v && typeof v === 'object' ? (v as Stored) : {}),
      (): Stored => ({}),
    ));
  return {
    async get(id, doc) {
      const entry = (await load())[id];
      return entry && entry.hash === documentHash(doc) && entry.url.startsWith('data:image/png')
        ? entry.url
        : undefined;
    },
    async put(id, doc, url) {
      const all = await load();
      all[id] = { hash: documentHash(doc), url };
      // A cache: when storage is full the thumbnail is simply rendered again next time.
      await storage.set(key, all).catch(() => undefined);
    },
  };
}
