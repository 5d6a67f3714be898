import type { KeyboardEvent, PointerEvent } from 'react';
import { useEditor, useSlice } from '../useEditor';
import type { Layout } from '../store/uiStore';

interface Props {
  /** Which layout size this splitter changes. */
  size: keyof Layout;
  /** 'x' for a vertical bar between columns, 'y' for a horizontal bar between rows. */
  axis: 'x' | 'y';
  /** +1 when dragging right/down grows the size, -1 when it shrinks it. */
  sign: 1 | -1;
  label: string;
}

/** A draggable, keyboard-operable splitter between two panels. */
export function Resizer({ size, axis, sign, label }: Props) {
  const { ui } = useEditor();
  const value = useSlice(ui, (s) => s.layout[size]);
  const onPointerDown = (e: PointerEvent<HTMLDivElement>) => {
    e.preventDefault();
    const start = axis === 'x' ? e.clientX : e.clientY;
    const from = ui.getState().layout[size];
    const el = e.currentTarget;
    el.setPointerCapture(e.pointerId);
    const move = (ev: globalThis.PointerEvent) => {
      const d = (axis === 'x' ? ev.clientX : ev.clientY) - start;
      ui.getState().setLayout({ [size]: from + sign * d });
    };
    const up = () => {
      el.removeEventListener('pointermove', move);
      el.removeEventListener('pointerup', up);
    };
    el.addEventListener('pointermove', move);
    el.addEventListener('pointerup', up);
  };
  const onKeyDown = (e: KeyboardEvent) => {
    const step = e.shiftKey ? 40 : 10;
    const grow: Record<string, number> =
      axis === 'x' ? { ArrowRight: sign, ArrowLeft: -sign } : { ArrowDown: sign, ArrowUp: -sign };
    const dir = grow[e.key];
    if (!dir) return;
    e.preventDefault();
    ui.getState().setLayout({ [size]: ui.getState().layout[size] + dir * step });
  };
  return (
    <div
      className={`sg-resizer is-${axis}`}
      role="separator"
      aria-orientation={axis === 'x' ? 'vertical' : 'horizontal'}
      aria-label={label}
      aria-valuenow={value}
      tabIndex={0}
      onPointerDown={onPointerDown}
      onKeyDown={onKeyDown}
    />
  );
}
