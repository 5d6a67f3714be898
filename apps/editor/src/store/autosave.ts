import { createStore, type StoreApi } from 'zustand/vanilla';
import { formatDiagnostics, LIMITS, type Catalog, type Diagnostic, type SceneDocument } from '@sdfgraph/graph';
import type { DocumentStore } from './documentStore';
import { createDrafts, updateIn, type Draft, type Drafts } from './drafts';
import {
  clearLastEdit,
  dropLastEdit,
  readLastEdits,
  reconcileLastEdits,
  writeLastEdit,
  type SyncStorage,
} from './lastEdit';
import { parseSaved, serializeForSave } from './savedText';

/** The asynchronous key-value store autosave writes to (idb-keyval in the app, a Map in tests). */
export interface AsyncStorage {
  get(key: string): Promise<unknown>;
  set(key: string, value: unknown): Promise<void>;
  /** Read-modify-write as one step that other tabs cannot interleave (idb-keyval's update). */
  update?(key: string, fn: (old: unknown) => unknown): Promise<void>;
}

/** 'conflict': another tab saved this scene first, so this tab's changes go to a draft. */
export type SaveStatus = 'saved' | 'unsaved' | 'saving' | 'error' | 'conflict';

export interface SaveState {
  status: SaveStatus;
  /** The last write failure, in words; null while writes succeed. */
  error: string | null;
  lastSavedAt: number | null;
  /** Set while another tab's newer save holds the autosave slot; this tab writes its draft instead. */
  conflict: { otherSavedAt: number } | null;
  /** The saved scene could not be opened on load; it was kept as a draft (until the user dismisses this). */
  restoreProblem: RestoreProblem | null;
}

/** A stored scene that failed to parse: what was wrong, and the text itself (kept as draft `draftId`). */
export interface RestoreProblem {
  /** The first problems, one a line, as a file's would be listed. */
  lines: string[];
  name: string;
  text: string;
  /** The draft it was kept as; null when even that write failed (then only this copy in memory holds it). */
  draftId: string | null;
}

export interface Autosave {
  state: StoreApi<SaveState>;
  drafts: Drafts;
  /** Writes now if anything is unsaved; resolves when the write finished (or failed). */
  flush(): Promise<void>;
  /**
   * Reads the last saved scene, validated; null when there is none or it no longer parses. A scene
   * that does not parse is kept as a draft and reported in `restoreProblem`. A newer copy left by
   * `pagehide` (see lastEdit.ts) is opened instead of the slot, or kept as a draft.
   */
  restore(): Promise<SceneDocument | null>;
  /** After a conflict: this tab's scene takes the autosave slot; the other tab's becomes a draft. */
  keepMine(): Promise<void>;
  /**
   * After a conflict: returns the other tab's saved scene for the editor to open (this tab's stays
   * a draft), or null when it cannot be read.
   */
  takeTheirs(): Promise<SceneDocument | null>;
  /**
   * Flushes when the page is hidden or unloaded (tab switch, close, mobile background), first
   * writing the scene synchronously to the last-edit copy, since the flush may not finish.
   */
  attach(target: Pick<Window, 'addEventListener' | 'removeEventListener'> & { document?: Document }): () => void;
  dispose(): void;
}

export const AUTOSAVE_KEY = 'sdfgraph:autosave';
/** The longest a change waits to be saved (plus the write itself). */
export const AUTOSAVE_INTERVAL_MS = 600;

/** What the autosave slot holds. `rev` counts saves, so a tab can tell that another one saved. */
interface Saved {
  text: string;
  savedAt: number;
  rev?: number;
  tab?: string;
}

function asSaved(raw: unknown): Saved | null {
  const r = raw as Saved | undefined;
  return r && typeof r.text === 'string' ? r : null;
}

/** Explains a storage failure to the user; a full disk is the usual cause. */
export function describeStorageError(e: unknown): string {
  const name = (e as { name?: string })?.name;
  if (name === 'QuotaExceededError')
    return 'Browser storage is full, so autosave failed. Save the scene to a file to keep your work.';
  const msg = (e as { message?: string })?.message ?? String(e);
  return `Autosave failed (${msg}). Save the scene to a file to keep your work.`;
}

const nameIn = (text: string): string => {
  try {
    return String((JSON.parse(text) as { name?: unknown }).name ?? '').slice(0, LIMITS.nameLength);
  } catch {
    return '';
  }
};

/**
 * Saves the document to `storage` at most `debounceMs` after the first unsaved change (a throttle,
 * so a long slider drag is saved while it goes on), and at once on `flush`. Status goes unsaved ->
 * saving -> saved, or to error with a message that stays until a write works.
 *
 * Each save is a compare-and-set on a revision counter: when another tab saved since this one
 * loaded or saved, this tab's version is written to a draft instead (status 'conflict'), and the
 * user chooses which version keeps the slot; the other is kept as a draft.
 */
export function createAutosave(
  docs: DocumentStore,
  storage: AsyncStorage,
  catalog: Catalog,
  options: {
    debounceMs?: number;
    key?: string;
    now?: () => number;
    tabId?: string;
    drafts?: Drafts;
    lastEdit?: SyncStorage | null;
  } = {},
): Autosave {
  const copies = options.lastEdit ?? null;
  const debounceMs = options.debounceMs ?? AUTOSAVE_INTERVAL_MS;
  const key = options.key ?? AUTOSAVE_KEY;
  const now = options.now ?? Date.now;
  const tabId = options.tabId ?? `tab-${now().toString(36)}-${Math.floor(Math.random() * 1e9).toString(36)}`;
  const drafts = options.drafts ?? createDrafts(storage);
  const state = createStore<SaveState>()(() => ({
    status: 'saved',
    error: null,
    lastSavedAt: null,
    conflict: null,
    restoreProblem: null,
  }));
  let savedDoc: SceneDocument = docs.getState().doc;
  /** The revision this tab last read or wrote; a slot at another revision was saved by another tab. */
  let baseRev = 0;
  let timer: ReturnType<typeof setTimeout> | null = null;
  let writing: Promise<void> | null = null;
  /** A closed tab's copy that restore opened: removed once this tab has saved the scene. */
  let openedCopy: string | null = null;

  /** Keeps text as a draft; false when storage refused it (then the caller must keep its copy). */
  const keepDraft = async (draft: Draft): Promise<boolean> => {
    try {
      await drafts.put(draft);
      return true;
    } catch {
      return false;
    }
  };

  /** Writes the slot unless another tab saved since baseRev; returns that tab's save time then. */
  const commit = async (text: string, savedAt: number): Promise<number | null> => {
    let other: number | null = null;
    let rev = baseRev;
    await updateIn(storage, key, (old) => {
      const prev = asSaved(old);
      if (prev && (prev.rev ?? 0) !== baseRev) {
        other = prev.savedAt;
        return old;
      }
      rev = (prev?.rev ?? 0) + 1;
      return { text, savedAt, rev, tab: tabId } satisfies Saved;
    });
    if (other === null) baseRev = rev;
    return other;
  };

  const write = async (): Promise<void> => {
    if (timer) clearTimeout(timer);
    timer = null;
    if (writing) await writing;
    const doc = docs.getState().doc;
    if (doc === savedDoc && state.getState().status !== 'error') return;
    state.setState({ status: 'saving' });
    writing = (async () => {
      try {
        const text = serializeForSave(doc);
        const savedAt = now();
        const held = state.getState().conflict;
        const other = held ? held.otherSavedAt : await commit(text, savedAt);
        if (other !== null) await drafts.put({ id: tabId, name: doc.name ?? '', text, savedAt, reason: 'conflict' });
        savedDoc = doc;
        clearLastEdit(copies, tabId, text);
        if (openedCopy) dropLastEdit(copies, openedCopy);
        openedCopy = null;
        const dirty = docs.getState().doc !== doc;
        const status = dirty ? 'unsaved' : other !== null ? 'conflict' : 'saved';
        state.setState({
          status,
          error: null,
          lastSavedAt: savedAt,
          conflict: other !== null ? { otherSavedAt: other } : null,
        });
        if (dirty) schedule();
      } catch (e) {
        state.setState({ status: 'error', error: describeStorageError(e) });
      } finally {
        writing = null;
      }
    })();
    await writing;
  };

  // A throttle, not a debounce: later changes do not push the pending write back.
  const schedule = () => {
    if (!timer) timer = setTimeout(() => void write(), debounceMs);
  };

  /** A stored scene that does not parse: kept as a draft and reported, never dropped. */
  const keepUnreadable = async (
    text: string,
    savedAt: number,
    id: string,
    errors: readonly Diagnostic[],
  ): Promise<boolean> => {
    const draftId = `unreadable-${id}`;
    const kept = await keepDraft({
      id: draftId,
      name: nameIn(text),
      text,
      savedAt: savedAt || now(),
      reason: 'unreadable',
    });
    const lines = formatDiagnostics(errors.slice(0, 5)).split('\n');
    if (errors.length > 5) lines.push(`... and ${errors.length - 5} more problems.`);
    state.setState({ restoreProblem: { lines, name: nameIn(text), text, draftId: kept ? draftId : null } });
    return kept;
  };

  /** The synchronous copy written when the page goes (a no-op while everything is saved). */
  const keepCopy = () => {
    const doc = docs.getState().doc;
    if (doc === savedDoc) return;
    try {
      writeLastEdit(copies, { tab: tabId, text: serializeForSave(doc), savedAt: now(), baseRev });
    } catch {
      // Serializing cannot fail for a document the store accepted; the flush still runs.
    }
  };

  const unsubscribe = docs.subscribe((s, prev) => {
    if (s.doc === prev.doc) return;
    if (s.doc === savedDoc) return;
    if (state.getState().status !== 'error') state.setState({ status: 'unsaved' });
    schedule();
  });

  return {
    state,
    drafts,
    flush: write,
    async restore() {
      let raw: Saved | null;
      try {
        raw = asSaved(await storage.get(key));
      } catch {
        // The slot cannot be read now; the copies stay for a load that can compare them with it.
        return null;
      }
      baseRev = raw?.rev ?? 0;
      const found = reconcileLastEdits(readLastEdits(copies), raw && { text: raw.text, rev: baseRev, tab: raw.tab });
      for (const e of found.saved) dropLastEdit(copies, e.tab);
      for (const e of found.drafts) {
        if (await keepDraft({ id: e.tab, name: nameIn(e.text), text: e.text, savedAt: e.savedAt, reason: 'unload' }))
          dropLastEdit(copies, e.tab);
      }
      let fromSlot: SceneDocument | null = null;
      if (raw) {
        const r = parseSaved(raw.text, catalog);
        if (r.ok) {
          fromSlot = r.value;
          savedDoc = r.value;
          state.setState({ lastSavedAt: raw.savedAt ?? null });
        } else await keepUnreadable(raw.text, raw.savedAt, `saved-rev${baseRev}`, r.errors);
      }
      if (found.open) {
        const r = parseSaved(found.open.text, catalog);
        if (r.ok) {
          // Not savedDoc: opening it is a change, so the autosave writes it to the slot.
          openedCopy = found.open.tab;
          return r.value;
        }
        if (await keepUnreadable(found.open.text, found.open.savedAt, found.open.tab, r.errors))
          dropLastEdit(copies, found.open.tab);
      }
      return fromSlot;
    },
    async keepMine() {
      if (writing) await writing;
      const doc = docs.getState().doc;
      const text = serializeForSave(doc);
      const savedAt = now();
      let displaced: Saved | null = null;
      let rev = 0;
      try {
        await updateIn(storage, key, (old) => {
          displaced = asSaved(old);
          rev = (displaced?.rev ?? 0) + 1;
          return { text, savedAt, rev, tab: tabId } satisfies Saved;
        });
        baseRev = rev;
        const other = displaced as Saved | null;
        if (other && other.tab !== tabId && other.text !== text) {
          await drafts.put({
            id: `${other.tab ?? 'tab'}-rev${other.rev ?? 0}`,
            name: nameIn(other.text),
            text: other.text,
            savedAt: other.savedAt,
            reason: 'replaced',
          });
        }
        await drafts.remove(tabId);
        savedDoc = doc;
        state.setState({
          status: docs.getState().doc === doc ? 'saved' : 'unsaved',
          error: null,
          lastSavedAt: savedAt,
          conflict: null,
        });
      } catch (e) {
        state.setState({ status: 'error', error: describeStorageError(e) });
      }
    },
    async takeTheirs() {
      // This tab's latest changes go to its draft first.
      await write();
      try {
        const raw = asSaved(await storage.get(key));
        const r = raw ? parseSaved(raw.text, catalog) : null;
        if (!raw || !r?.ok) return null;
        baseRev = raw.rev ?? 0;
        savedDoc = r.value;
        state.setState({ status: 'saved', error: null, lastSavedAt: raw.savedAt, conflict: null });
        return r.value;
      } catch {
        return null;
      }
    },
    attach(target) {
      const onHide = () => {
        keepCopy();
        void write();
      };
      const onVisibility = () => {
        if (target.document?.visibilityState === 'hidden') onHide();
      };
      target.addEventListener('pagehide', onHide);
      target.document?.addEventListener('visibilitychange', onVisibility);
      return () => {
        target.removeEventListener('pagehide', onHide);
        target.document?.removeEventListener('visibilitychange', onVisibility);
      };
    },
    dispose() {
      if (timer) clearTimeout(timer);
      unsubscribe();
    },
  };
}
