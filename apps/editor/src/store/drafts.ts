import { createStore, type StoreApi } from 'zustand/vanilla';
import { LIMITS } from '@sdfgraph/graph';
import type { AsyncStorage } from './autosave';

/**
 * A version of a scene kept aside so that nothing is lost: this tab's version when another tab saved
 * first ('conflict'); the other tab's version when this tab chose to keep its own ('replaced'); a
 * saved scene that no longer opens ('unreadable'); the work a file, preset or share link was opened
 * over ('opened'); the last changes of a closed tab that another tab's save had overtaken ('unload');
 * the saved scene, when the scene of a page that died while drawing was reopened over it ('crash').
 */
export interface Draft {
  id: string;
  name: string;
  /** The serialized document. */
  text: string;
  savedAt: number;
  reason: DraftReason;
}

export const DRAFT_REASONS = ['conflict', 'replaced', 'unreadable', 'opened', 'unload', 'crash'] as const;
export type DraftReason = (typeof DRAFT_REASONS)[number];

export interface DraftsState {
  drafts: Draft[];
}

export interface Drafts {
  state: StoreApi<DraftsState>;
  load(): Promise<void>;
  /** Adds a draft, or replaces the one with the same id. */
  put(draft: Draft): Promise<void>;
  remove(id: string): Promise<void>;
}

export const DRAFTS_KEY = 'sdfgraph:drafts';
/** The oldest drafts go past this many. */
export const MAX_DRAFTS = 20;

function readDrafts(raw: unknown): Draft[] {
  if (!Array.isArray(raw)) return [];
  return raw
    .filter((d): d is Draft => !!d && typeof d.id === 'string' && typeof d.text === 'string')
    .map((d) => ({
      id: d.id,
      name: typeof d.name === 'string' ? d.name.slice(0, LIMITS.nameLength) : '',
      text: d.text,
      savedAt: Number(d.savedAt) || 0,
      reason: DRAFT_REASONS.includes(d.reason) ? d.reason : 'conflict',
    }));
}

/** Read-modify-write in one step where the storage can (IndexedDB: one transaction, so tabs cannot interleave). */
export function updateIn(storage: AsyncStorage, key: string, fn: (old: unknown) => unknown): Promise<void> {
  if (storage.update) return storage.update(key, fn);
  return storage.get(key).then((old) => storage.set(key, fn(old)));
}

/** The recovered drafts, kept in IndexedDB next to the autosave. */
export function createDrafts(storage: AsyncStorage, key = DRAFTS_KEY): Drafts {
  const state = createStore<DraftsState>()(() => ({ drafts: [] }));
  const change = async (fn: (list: Draft[]) => Draft[]) => {
    let next: Draft[] = [];
    await updateIn(storage, key, (old) => (next = fn(readDrafts(old))));
    state.setState({ drafts: next });
  };
  return {
    state,
    async load() {
      try {
        state.setState({ drafts: readDrafts(await storage.get(key)) });
      } catch {
        // Drafts are a safety net; unreadable storage leaves the list empty.
      }
    },
    put: (draft) => change((list) => [...list.filter((d) => d.id !== draft.id), draft].slice(-MAX_DRAFTS)),
    remove: (id) => change((list) => list.filter((d) => d.id !== id)),
  };
}
