import { useEditor, useSlice } from '../useEditor';
import { downloadDraft, keepThisTabVersion, openOtherTabVersion, saveToFile } from '../actions';

/**
 * Notices that stay until the user acts, under the toolbar: a failing autosave (a full disk), an
 * autosaved scene that could not be opened, safe mode after a crash while drawing, and a save
 * conflict with another tab. Each says what happened, what is kept, and offers the way out.
 */
export function Banners() {
  const editor = useEditor();
  const safeMode = useSlice(editor.ui, (s) => s.safeMode);
  const conflict = useSlice(editor.autosave.state, (s) => s.conflict);
  const drafts = useSlice(editor.autosave.drafts.state, (s) => s.drafts.length);
  const saveError = useSlice(editor.autosave.state, (s) => s.error);
  const unreadable = useSlice(editor.autosave.state, (s) => s.restoreProblem);
  // The wrapper always renders: it is the (empty, zero-height) second row of the app grid.
  return (
    <div className="sg-banners">
      {saveError && (
        <div className="sg-banner is-error" role="alert" aria-label="Autosave failed" data-testid="storage-banner">
          <strong>Autosave failed.</strong>
          <span>{saveError} Your work is still here in this tab; autosave tries again with each change.</span>
          <button type="button" onClick={() => saveToFile(editor)}>
            Download scene file
          </button>
          <button type="button" onClick={() => void editor.autosave.flush()}>
            Try again
          </button>
        </div>
      )}
      {unreadable && (
        <div
          className="sg-banner is-error"
          role="alert"
          aria-label="Saved scene not opened"
          data-testid="restore-banner"
        >
          <strong>The autosaved scene could not be opened.</strong>
          <div className="sg-banner-body">
            {unreadable.draftId
              ? 'It is kept unchanged under Drafts, and the editor opened without it. Download it to fix it by hand; the problems:'
              : 'Browser storage refused to keep it as a draft, so download it now: it is only in this tab. The problems:'}
            <ul className="sg-banner-problems" aria-label="Problems of the saved scene">
              {unreadable.lines.map((line, i) => (
                <li key={i}>{line}</li>
              ))}
            </ul>
          </div>
          <button type="button" onClick={() => downloadDraft(unreadable)}>
            Download saved scene
          </button>
          {unreadable.draftId && (
            <button type="button" className="sg-link" onClick={() => editor.ui.getState().openDialog('drafts')}>
              Drafts
            </button>
          )}
          <button type="button" onClick={() => editor.autosave.state.setState({ restoreProblem: null })}>
            Dismiss
          </button>
        </div>
      )}
      {safeMode && (
        <div className="sg-banner is-warn" role="alert" aria-label="Safe mode" data-testid="safe-mode-banner">
          <strong>Safe mode.</strong>
          <span>
            The editor stopped while drawing this scene last time, so the view now uses few ray-march steps, no effects
            and a small image. Your scene and its settings are unchanged.
          </span>
          <button type="button" onClick={() => editor.ui.getState().setSafeMode(false)}>
            Draw normally
          </button>
        </div>
      )}
      {conflict && (
        <div className="sg-banner is-info" role="alert" aria-label="Save conflict" data-testid="conflict-banner">
          <strong>Changed in another tab.</strong>
          <span>
            Another tab saved this scene after this tab opened it, so this tab&apos;s changes are saved as a draft
            instead of over that work. Choose which version stays autosaved; the other is kept under Drafts.
          </span>
          <button type="button" onClick={() => void openOtherTabVersion(editor)}>
            Open the other tab&apos;s version
          </button>
          <button type="button" onClick={() => void keepThisTabVersion(editor)}>
            Keep this tab&apos;s version
          </button>
          {drafts > 0 && (
            <button type="button" className="sg-link" onClick={() => editor.ui.getState().openDialog('drafts')}>
              Drafts ({drafts})
            </button>
          )}
        </div>
      )}
    </div>
  );
}
