import { useEditor, useSlice } from '../useEditor';
import type { SaveStatus as SaveStatusKind } from '../store/autosave';

const TEXT = {
  saved: 'All changes saved',
  unsaved: 'Unsaved changes',
  saving: 'Saving…',
  error: 'Autosave failed',
  conflict: 'Saved as a draft',
} as const satisfies Record<SaveStatusKind, string>;

/** Autosave status in the toolbar; failures and conflicts are explained in a banner (Banners). */
export function SaveStatus() {
  const editor = useEditor();
  const status = useSlice(editor.autosave.state, (s) => s.status);
  const error = useSlice(editor.autosave.state, (s) => s.error);
  return (
    <div
      className={`sg-save-status is-${status}`}
      role="status"
      aria-live="polite"
      data-testid="save-status"
      data-status={status}
      title={error ?? undefined}
    >
      <span className="sg-save-dot" aria-hidden="true" />
      <span>{TEXT[status]}</span>
    </div>
  );
}
