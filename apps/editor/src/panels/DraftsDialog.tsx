import { useEditor, useSlice } from '../useEditor';
import { downloadDraft, openDraft } from '../actions';
import type { DraftReason } from '../store/drafts';
import { Modal } from '../shared/Modal';

const REASON = {
  conflict: 'kept when another tab had saved first',
  replaced: 'kept when a tab chose to keep its own version',
  unreadable: 'the autosaved scene, which could not be opened',
  opened: 'kept when another scene was opened over it',
  unload: 'last changes of a closed tab, kept when another tab had saved since',
  crash: 'the saved scene, kept when the scene of a page that stopped while drawing was reopened',
} as const satisfies Record<DraftReason, string>;

/** Versions of the scene kept aside so that nothing is lost; each can be opened, downloaded or deleted. */
export function DraftsDialog() {
  const editor = useEditor();
  const drafts = useSlice(editor.autosave.drafts.state, (s) => s.drafts);
  const close = () => editor.ui.getState().openDialog(null);
  return (
    <Modal title="Drafts" onClose={close} wide>
      {drafts.length === 0 ? (
        <p className="sg-muted">
          No drafts. Drafts appear when two tabs save the same scene, when a scene is opened over unsaved work, or when
          a saved scene cannot be opened.
        </p>
      ) : (
        <ul className="sg-drafts" aria-label="Drafts">
          {[...drafts].reverse().map((d) => (
            <li key={d.id}>
              <span className="sg-draft-name">{d.name || 'Untitled'}</span>
              <span className="sg-muted">
                {new Date(d.savedAt).toLocaleString()} · {REASON[d.reason]}
              </span>
              <span className="sg-grow" />
              <button type="button" onClick={() => openDraft(editor, d)}>
                Open
              </button>
              <button type="button" onClick={() => downloadDraft(d)}>
                Download
              </button>
              <button type="button" onClick={() => void editor.autosave.drafts.remove(d.id)}>
                Delete
              </button>
            </li>
          ))}
        </ul>
      )}
      <div className="sg-dialog-actions">
        <button type="button" onClick={close}>
          Close
        </button>
      </div>
    </Modal>
  );
}
