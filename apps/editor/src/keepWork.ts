import type { SceneDocument } from '@sdfgraph/graph';
import type { Editor } from './editor';
import { serializeForSave } from './store/savedText';

/**
 * Opening a scene (a file, a preset, a share link, a draft, New) replaces the autosaved one at the
 * next save, and undo history ends with the page. So before the editor's scene is replaced, the
 * user's work in it is kept as a draft. A scene that is an unchanged copy of something opened (the
 * file, preset or link still holds it) is not: `editor.reproducible` remembers those documents.
 */

/**
 * Keeps the current scene as a draft when it holds work of the user's, before `next` replaces it.
 * Returns true when a draft is being written. A failed write is reported; the scene stays one Undo away.
 */
export function keepWorkAsDraft(e: Editor, next: SceneDocument, now = Date.now()): boolean {
  const doc = e.docs.getState().doc;
  if (doc === next || e.reproducible.has(doc)) return false;
  const text = serializeForSave(doc);
  e.autosave.drafts
    .put({ id: `opened-${now.toString(36)}`, name: doc.name ?? '', text, savedAt: now, reason: 'opened' })
    .catch(() => {
      e.ui
        .getState()
        .toast(
          'Your previous scene could not be kept under Drafts (browser storage refused it); Undo still returns to it, or save it to a file.',
          'error',
        );
    });
  return true;
}

/** Replaces the scene with `doc`, an unchanged copy of a file, preset, link or draft (one undoable step). */
export function openOver(e: Editor, doc: SceneDocument): { keptDraft: boolean } {
  const keptDraft = keepWorkAsDraft(e, doc);
  e.reproducible.add(doc);
  e.docs.getState().replaceDocument(doc);
  return { keptDraft };
}
