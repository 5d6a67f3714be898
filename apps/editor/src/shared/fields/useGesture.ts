import { useCallback, useEffect, useRef } from 'react';
import { useEditor } from '../../useEditor';

/**
 * One history entry per continuous edit: `start()` pauses undo tracking (on pointer down), the
 * gesture ends on the next pointer up anywhere, on blur, or when the component unmounts.
 */
export function useGesture(): { start(): void; end(): void } {
  const { docs } = useEditor();
  const active = useRef(false);
  const end = useCallback(() => {
    if (!active.current) return;
    active.current = false;
    window.removeEventListener('pointerup', end);
    window.removeEventListener('pointercancel', end);
    docs.getState().endGesture();
  }, [docs]);
  const start = useCallback(() => {
    if (active.current) return;
    active.current = true;
    docs.getState().beginGesture();
    window.addEventListener('pointerup', end);
    window.addEventListener('pointercancel', end);
  }, [docs, end]);
  useEffect(() => end, [end]);
  return { start, end };
}

/** A gesture that lasts while a text field has focus: all its keystrokes make one undo step. */
export function useTextGesture(): { start(): void; end(): void } {
  const { docs } = useEditor();
  const active = useRef(false);
  const end = useCallback(() => {
    if (!active.current) return;
    active.current = false;
    docs.getState().endGesture();
  }, [docs]);
  const start = useCallback(() => {
    if (active.current) return;
    active.current = true;
    docs.getState().beginGesture();
  }, [docs]);
  useEffect(() => end, [end]);
  return { start, end };
}
