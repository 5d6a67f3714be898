import { useMemo } from 'react';
import { useEditor } from '../useEditor';
import { shareUrl } from '../actions';
import { Modal } from '../shared/Modal';

/** Shows the share link (the scene compressed into the URL hash) with a copy button. */
export function ShareDialog() {
  const editor = useEditor();
  const url = useMemo(() => shareUrl(editor), [editor]);
  const close = () => editor.ui.getState().openDialog(null);
  const copy = async () => {
    try {
      await navigator.clipboard.writeText(url);
      editor.ui.getState().toast('Link copied to the clipboard.');
      close();
    } catch {
      editor.ui.getState().toast('The browser refused clipboard access; copy the link from the box.', 'error');
    }
  };
  return (
    <Modal title="Share this scene" onClose={close} wide>
      <p className="sg-muted">
        The whole scene is in the link ({url.length.toLocaleString()} characters); nothing is uploaded.
      </p>
      <input
        className="sg-share-url"
        type="text"
        readOnly
        value={url}
        aria-label="Share link"
        onFocus={(e) => e.target.select()}
      />
      <div className="sg-dialog-actions">
        <button type="button" onClick={() => void copy()} autoFocus>
          Copy link
        </button>
        <button type="button" onClick={close}>
          Close
        </button>
      </div>
    </Modal>
  );
}
