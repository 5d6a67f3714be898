import type { SceneDocument } from '@sdfgraph/graph';
import { serializeForSave } from '../store/savedText';
import { webLockLiveness, type TabLiveness } from './tabLocks';

/** Where the markers live: localStorage, whose writes are synchronous and survive a killed page. */
export type MarkerStorage = Pick<Storage, 'getItem' | 'setItem' | 'removeItem' | 'key' | 'length'>;

/** Each tab's marker is its own key, this prefix and the tab id: tabs never write over each other's. */
export const DRAWING_PREFIX = 'sdfgraph:drawing:';
/** The one shared key of versions before markers named their tab; read as a dead tab's marker. */
const LEGACY_KEY = 'sdfgraph:drawing';

/** Recorded before a new shader or new render options are drawn; cleared once frames show they work. */
export interface DrawingMarker {
  /** The page that wrote it ('' for a marker of an older version). */
  tab: string;
  at: number;
  /** The scene being drawn, serialized (null when it did not fit in storage). */
  text: string | null;
}

export interface CrashGuard {
  /** This page's id; its marker is `DRAWING_PREFIX + tab`. */
  readonly tab: string;
  /**
   * The newest marker of a page that died while drawing (null when none did). Markers of tabs that
   * are still open are theirs: a tab compiling in the background is not a crash. The dead markers
   * are removed, so each crash is recovered once.
   */
  takeLeftover(): Promise<DrawingMarker | null>;
  /** A new shader or new options are about to be drawn for `doc`. */
  arm(doc: SceneDocument): void;
  /** Nothing new will be drawn after all (the shader failed; the proven one stays). */
  disarm(): void;
  /** The renderer drew a frame. */
  frame(): void;
  /** Clears the marker on a normal exit (pagehide), which is not a crash. Returns the undo function. */
  attach(target: Pick<Window, 'addEventListener' | 'removeEventListener'>): () => void;
}

export interface CrashGuardOptions {
  goodFrames?: number;
  now?: () => number;
  raf?: (fn: () => void) => void;
  /** This page's id (a random one by default). */
  tab?: string;
  /** Tells which tabs are open (Web Locks by default). */
  liveness?: TabLiveness;
}

function parseMarker(raw: string | null, tab: string): DrawingMarker | null {
  if (!raw) return null;
  try {
    const m = JSON.parse(raw) as Partial<DrawingMarker>;
    return { tab, at: Number(m.at) || 0, text: typeof m.text === 'string' ? m.text : null };
  } catch {
    return null;
  }
}

/** Every marker in storage, keyed by its storage key. */
function readMarkers(storage: MarkerStorage | null): Map<string, DrawingMarker> {
  const found = new Map<string, DrawingMarker>();
  try {
    if (!storage) return found;
    const keys = Array.from({ length: storage.length }, (_, i) => storage.key(i)).filter(
      (k): k is string => k === LEGACY_KEY || !!k?.startsWith(DRAWING_PREFIX),
    );
    for (const key of keys) {
      const marker = parseMarker(storage.getItem(key), key === LEGACY_KEY ? '' : key.slice(DRAWING_PREFIX.length));
      if (marker) found.set(key, marker);
    }
  } catch {
    // Unreadable storage holds no marker we could use.
  }
  return found;
}

function newTabId(): string {
  return globalThis.crypto?.randomUUID?.() ?? `${Date.now().toString(36)}-${Math.random().toString(36).slice(2)}`;
}

/**
 * The crash-loop guard. If the page dies while drawing a scene (a driver crash, a GPU hang that
 * takes the tab down, memory), its marker stays in storage, and the next load opens that scene in
 * safe mode instead of dying again. A scene counts as drawn once a frame was drawn and `goodFrames`
 * animation frames followed it: a wedged GPU stalls animation frames too. Each page marks its own
 * key and holds its tab's liveness, so a marker counts as a crash only once its page is gone; where
 * the browser cannot tell (no Web Locks), every other page's marker counts, as a crash might.
 */
export function createCrashGuard(storage: MarkerStorage | null, options: CrashGuardOptions = {}): CrashGuard {
  const goodFrames = options.goodFrames ?? 3;
  const now = options.now ?? Date.now;
  const raf = options.raf ?? ((fn: () => void) => requestAnimationFrame(() => fn()));
  const tab = options.tab ?? newTabId();
  const liveness = options.liveness ?? webLockLiveness();
  const key = DRAWING_PREFIX + tab;
  liveness.hold(tab);
  /** Counts arms, so a frame confirms only the arm it followed. */
  let seq = 0;
  let armed = false;
  let confirming = 0;

  const write = (marker: DrawingMarker) => {
    try {
      storage?.setItem(key, JSON.stringify(marker));
    } catch {
      // A full localStorage: keep the marker without the scene (the autosave still has it).
      try {
        storage?.setItem(key, JSON.stringify({ ...marker, text: null }));
      } catch {
        // Nothing to be done; the guard is a safety net.
      }
    }
  };
  const clear = () => {
    armed = false;
    try {
      storage?.removeItem(key);
    } catch {
      // See write.
    }
  };

  return {
    tab,
    async takeLeftover() {
      const alive = await liveness.aliveTabs();
      let newest: DrawingMarker | null = null;
      for (const [k, marker] of readMarkers(storage)) {
        if (marker.tab === tab || alive?.has(marker.tab)) continue;
        if (!newest || marker.at > newest.at) newest = marker;
        try {
          storage?.removeItem(k);
        } catch {
          // See write.
        }
      }
      return newest;
    },
    arm(doc) {
      seq++;
      armed = true;
      let text: string | null;
      try {
        text = serializeForSave(doc);
      } catch {
        text = null;
      }
      write({ tab, at: now(), text });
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
