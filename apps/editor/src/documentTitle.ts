import { useEffect } from 'react';
import type { SaveStatus } from './store/autosave';
import { useEditor, useSlice } from './useEditor';

/** Save states in which the latest edits are not kept anywhere yet: the tab title then carries a dot. */
const UNSAVED: ReadonlySet<SaveStatus> = new Set(['unsaved', 'saving', 'error']);

/**
 * The browser tab's title: the scene's name, so several open scenes can be told apart, with a leading
 * dot while edits are not yet saved (as editors with autosave mark a dirty tab; issue 19, item 7).
 */
export function documentTitle(name: string | undefined, status: SaveStatus): string {
  return `${UNSAVED.has(status) ? '• ' : ''}${name?.trim() || 'Untitled'} — sdfgraph`;
}

/** Keeps `document.title` in step with the scene's name and save state. */
export function useDocumentTitle(): void {
  const editor = useEditor();
  const name = useSlice(editor.docs, (s) => s.doc.name);
  const status = useSlice(editor.autosave.state, (s) => s.status);
  useEffect(() => {
    document.title = documentTitle(name, status);
  }, [name, status]);
}
