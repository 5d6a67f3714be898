import { useEditor, useSlice } from '../useEditor';
import { Modal } from '../shared/Modal';

/** Lists every problem of a refused file or link; the current scene was left as it was. */
export function ImportErrorsDialog() {
  const { ui } = useEditor();
  const { source, lines } = useSlice(ui, (s) => s.importErrors);
  return (
    <Modal title="Could not open the scene" onClose={() => ui.getState().openDialog(null)} wide>
      <p>
        <strong>{source}</strong> was not opened because it has {lines.length} problem{lines.length === 1 ? '' : 's'}.
        Your current scene is unchanged.
      </p>
      <ul className="sg-import-errors" aria-label="Import problems">
        {lines.map((l, i) => (
          <li key={i}>{l}</li>
        ))}
      </ul>
      <div className="sg-dialog-actions">
        <button type="button" onClick={() => ui.getState().openDialog(null)}>
          Close
        </button>
      </div>
    </Modal>
  );
}
