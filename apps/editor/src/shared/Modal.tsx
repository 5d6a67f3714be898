import { useEffect, useRef, type ReactNode } from 'react';

/** A modal dialog (native <dialog>, so focus is trapped and Escape closes it). */
export function Modal({
  title,
  onClose,
  children,
  wide,
}: {
  title: string;
  onClose(): void;
  children: ReactNode;
  wide?: boolean;
}) {
  const ref = useRef<HTMLDialogElement>(null);
  useEffect(() => {
    const d = ref.current;
    if (d && !d.open) d.showModal();
    return () => d?.close();
  }, []);
  return (
    <dialog
      ref={ref}
      className={`sg-dialog${wide ? ' is-wide' : ''}`}
      aria-label={title}
      onCancel={(e) => {
        e.preventDefault();
        onClose();
      }}
      onClick={(e) => e.target === ref.current && onClose()}
    >
      <header className="sg-dialog-head">
        <h2>{title}</h2>
        <button type="button" className="sg-small" aria-label="Close" onClick={onClose}>
          ✕
        </button>
      </header>
      <div className="sg-dialog-body">{children}</div>
    </dialog>
  );
}
