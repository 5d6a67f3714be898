import type { SceneDocument } from '@sdfgraph/graph';
import { serializeForSave } from '../store/savedText';

/** Where the marker lives: localStorage, whose writes are synchronous and survive a killed page. */
export type MarkerStorage = Pick<Storage, 'getItem' | 'setItem' | 'removeItem'>;

export const DRAWING_KEY = 'sdfgraph:drawing';

/** Recorded before a new shader or new render options are drawn; cleared once frames show they work. */
export interface DrawingMarker {
  at: number;
  /** The scene being drawn, serialized (null when it did not fit in storage). */
  text: string | null;
}

export interface CrashGuard {
  /** The marker of a page that died while drawing, read when the guard was made (null after a clean exit). */
  readonly leftover: DrawingMarker | null;
  /** A new shader or new options are about to be drawn for `doc`. */
  arm(doc: SceneDocument): void;
  /** Nothing new will be drawn after all (the shader failed; the proven one stays). */
  disarm(): void;
  /** The renderer drew a frame. */
  frame(): void;
  /** Clears the marker on a normal exit (pagehide), which is not a crash. Returns the undo function. */
  attach(target: Pick<Window, 'addEventListener' | 'removeEventListener'>): () => void;
}

function readMarker(storage: MarkerStorage | null): DrawingMarker | null {
  try {
    const raw = storage?.getItem(DRAWING_KEY);
    if (!raw) return null;
    const m = JSON.parse(raw) as Partial<DrawingMarker>;
    return { at: Number(m.at) || 0, text: typeof m.text === 'string' ? m.text : null };
  } catch {
    return null;
  }
}

/**
 * The crash-loop guard. If the page dies while drawing a scene (a driver crash, a GPU hang that
 * takes the tab down, memory), the marker stays in storage, and the next load opens that scene in
 * safe mode instead of dying again. A scene counts as drawn once a frame was drawn and `goodFrames`
 * animation frames followed it: a wedged GPU stalls animation frames too.
 */
export function createCrashGuard(storage: MarkerStorage | null, options: { goodFrames?: number; now?: () => number; raf?: (fn: () => void) => void } = {}): CrashGuard {
  const goodFrames = options.goodFrames ?? 3;
  const now = options.now ?? Date.now;
  const raf = options.raf ?? ((fn: () => void) => requestAnimationFrame(() => fn()));
  const leftover = readMarker(storage);
  /** Counts arms, so a frame confirms only the arm it followed. */
  let seq = 0;
  let armed = false;
  let confirming = 0;

  const write = (marker: DrawingMarker) => {
    try {
      storage?.setItem(DRAWING_KEY, JSON.stringify(marker));
    } catch {
      // A full localStorage: keep the marker without the scene (the autosave still has it).
      try {
        storage?.setItem(DRAWING_KEY, JSON.stringify({ ...marker, text: null }));
      } catch {
        // Nothing to be done; the guard is a safety net.
      }
    }
  };
  const clear = () => {
    armed = false;
    try {
      storage?.removeItem(DRAWING_KEY);
    } catch {
      // See write.
    }
  };

  return {
    leftover,
    arm(doc) {
      seq++;
      armed = true;
      let text: string | null = null;
      try {
        text = serializeForSave(doc);
      } catch {
        text = null;
      }
      write({ at: now(), text });
    },
    disarm: clear,
    frame() {
      if (!armed || confirming === seq) return;
      const generation = (confirming = seq);
      let left = goodFrames;
      const tick = () => {
        // A newer arm restarts the count with its own first frame.
        if (!armed || seq !== generation) return;
        if (--left <= 0) clear();
        else raf(tick);
      };
      raf(tick);
    },
    attach(target) {
      const onHide = () => clear();
      target.addEventListener('pagehide', onHide);
      return () => target.removeEventListener('pagehide', onHide);
    },
  };
}
