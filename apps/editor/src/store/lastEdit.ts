/**
 * The last-moment copy of a tab's scene. An IndexedDB write started in `pagehide` is not sure to
 * finish before the page goes (a reload 50 ms after an edit lost it 14 times in 16), but a
 * localStorage write is synchronous: it is done when `setItem` returns. So when the page is hidden
 * or closed with unsaved changes, the tab writes its scene here at once, and the next load puts it
 * back (see `reconcileLastEdits`). Each tab has its own key, so tabs never overwrite each other.
 */

/** The synchronous storage the copy goes to: window.localStorage in the app. */
export interface SyncStorage {
  getItem(key: string): string | null;
  setItem(key: string, value: string): void;
  removeItem(key: string): void;
  readonly length: number;
  key(index: number): string | null;
}

export const LAST_EDIT_PREFIX = 'sdfgraph:last-edit:';

/** One tab's copy. `baseRev` is the autosave revision the copy's changes were made on top of. */
export interface LastEdit {
  tab: string;
  text: string;
  savedAt: number;
  baseRev: number;
}

/** Writes the tab's copy; false when storage refused it (full), and then nothing was written. */
export function writeLastEdit(storage: SyncStorage | null, edit: LastEdit): boolean {
  try {
    storage?.setItem(LAST_EDIT_PREFIX + edit.tab, JSON.stringify(edit));
    return !!storage;
  } catch {
    // The IndexedDB write started beside this one may still finish; nothing more can be done now.
    return false;
  }
}

/** Removes the tab's copy once the autosave holds the same text (or a draft does). */
export function clearLastEdit(storage: SyncStorage | null, tab: string, text: string): void {
  try {
    const raw = storage?.getItem(LAST_EDIT_PREFIX + tab);
    if (raw && readEdit(raw)?.text === text) storage!.removeItem(LAST_EDIT_PREFIX + tab);
  } catch {
    // Left in place, the copy is recognised as already saved on the next load.
  }
}

function readEdit(raw: string): LastEdit | null {
  try {
    const e = JSON.parse(raw) as Partial<LastEdit>;
    if (typeof e.tab !== 'string' || typeof e.text !== 'string') return null;
    return { tab: e.tab, text: e.text, savedAt: Number(e.savedAt) || 0, baseRev: Number(e.baseRev) || 0 };
  } catch {
    return null;
  }
}

/** Every tab's copy in storage, oldest first. */
export function readLastEdits(storage: SyncStorage | null): LastEdit[] {
  const out: LastEdit[] = [];
  try {
    if (!storage) return out;
    for (let i = 0; i < storage.length; i++) {
      const key = storage.key(i);
      if (!key?.startsWith(LAST_EDIT_PREFIX)) continue;
      const edit = readEdit(storage.getItem(key) ?? '');
      if (edit) out.push(edit);
    }
  } catch {
    // Unreadable storage: the autosave alone decides.
  }
  return out.sort((a, b) => a.savedAt - b.savedAt);
}

/**
 * Decides what the copies left by closed tabs mean, given the autosave slot's text and revision.
 * A copy holding the slot's text was saved after all. Of the copies made on top of the slot's
 * revision (no other tab saved since), the newest is the scene to open; every other copy differs
 * from what is saved (another tab saved since, or a newer copy won) and becomes a draft.
 */
export function reconcileLastEdits(
  edits: readonly LastEdit[],
  slot: { text: string; rev: number; tab?: string } | null,
): { open: LastEdit | null; drafts: LastEdit[]; saved: LastEdit[] } {
  const saved = edits.filter((e) => slot !== null && e.text === slot.text);
  const unsaved = edits.filter((e) => !saved.includes(e));
  // The slot written last by the copy's own tab is older than the copy (a save that finished after
  // the copy was made, of changes before it), so the copy is on top of it too.
  const onTop = unsaved.filter(
    (e) => e.baseRev === (slot?.rev ?? 0) || (slot?.tab !== undefined && slot.tab === e.tab),
  );
  const open = onTop.length > 0 ? onTop[onTop.length - 1] : null;
  return { open, drafts: unsaved.filter((e) => e !== open), saved };
}

/** Removes a copy whatever it holds (after the load has kept it as the scene or as a draft). */
export function dropLastEdit(storage: SyncStorage | null, tab: string): void {
  try {
    storage?.removeItem(LAST_EDIT_PREFIX + tab);
  } catch {
    // See clearLastEdit.
  }
}
