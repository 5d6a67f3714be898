import { useEditor, useSlice } from '../useEditor';

/** Short messages in the corner; errors are announced assertively. */
export function Toasts() {
  const { ui } = useEditor();
  const toasts = useSlice(ui, (s) => s.toasts);
  return (
    <div className="sg-toasts" aria-live="polite">
      {toasts.map((t) => (
        <div key={t.id} className={`sg-toast is-${t.kind}`} role={t.kind === 'error' ? 'alert' : 'status'}>
          <span>{t.text}</span>
          <button
            type="button"
            className="sg-small"
            aria-label="Dismiss"
            onClick={() => ui.getState().dismissToast(t.id)}
          >
            ✕
          </button>
        </div>
      ))}
    </div>
  );
}
