import { get as idbGet, set as idbSet, update as idbUpdate } from 'idb-keyval';
import { CATALOG, compileGraph, type CompileResult } from '@sdfgraph/compiler';
import { formatDiagnostics, type SceneDocument } from '@sdfgraph/graph';
import { DEFAULT_PRESET_ID, getPreset } from '@sdfgraph/presets';
import { createAutosave, type AsyncStorage, type Autosave } from './store/autosave';
import { createDocumentStore, type DocumentStore } from './store/documentStore';
import { createLibrary, type Library } from './store/library';
import { decodeShareHash } from './store/share';
import type { SyncStorage } from './store/lastEdit';
import { openOver } from './keepWork';
import { parseSaved, serializeForSave } from './store/savedText';
import { createUiStore, type KeyValueStorage, type UiState } from './store/uiStore';
import { createStore, type StoreApi } from 'zustand/vanilla';
import { createLiveView, type LiveView } from './viewport/liveView';
import type { ViewportRenderer } from './viewport/rendererTypes';
import { defaultScene } from './defaultScene';
import { createThumbnailCache, type ThumbnailCache } from './viewport/thumbnailCache';
import { createCrashGuard, type CrashGuard, type DrawingMarker, type MarkerStorage } from './viewport/crashGuard';
import { createShaderFaults, type ShaderFaults } from './debug/shaderFaults';
import type { Rect } from './canvas/placement';
import { createPlayback, type Playback } from './store/playback';
import { createAnimator, type Animator } from './viewport/animator';

/**
 * Everything the editor's components share, created once per page: the document store (with undo),
 * UI/layout state, autosave and the group library. React code reads these through `useEditor()`.
 */
export interface Editor {
  docs: DocumentStore;
  ui: StoreApi<UiState>;
  autosave: Autosave;
  library: Library;
  /** Registered by the canvas so toolbar and shortcuts can frame the graph. */
  canvasActions: {
    frameAll(): void;
    center(): { x: number; y: number };
    /** The part of the canvas the user can see and reach (toolbar and zoom controls taken off), in flow coordinates. */
    view(): Rect;
    /** Pans the canvas so that `rect` (flow coordinates) is in sight. */
    reveal(rect: Rect): void;
    sizes(): Map<string, { width: number; height: number }>;
  };
  /** Compiles the graph as it changes and feeds the renderer (whenever one is attached). */
  live: LiveView;
  /** Preset thumbnails already shown this visit (preset id -> PNG data URL; '' when it failed). */
  thumbnails: Map<string, string>;
  /** Thumbnails kept between visits. */
  thumbnailCache: ThumbnailCache;
  /** The renderer, once the viewport has created it (null without WebGL). */
  view: StoreApi<ViewHandles>;
  /** Remembers the scene being drawn until frames show it works (crash-loop guard, safe mode). */
  crashGuard: CrashGuard;
  /** Test hook for shader failures (window.__sdfgraph.debug). */
  faults: ShaderFaults;
  /**
   * Documents that are unchanged copies of something opened (the first-visit scene, a file, preset,
   * link or draft): replacing one of them loses nothing, so no draft is kept (see keepWork.ts).
   */
  reproducible: WeakSet<SceneDocument>;
  /** The timeline's playhead (time, playing, selected key). */
  playback: Playback;
  /** Samples the keyframes at the playhead into the renderer (the live view shows `animator.frameOf(doc)`). */
  animator: Animator;
}

export interface ViewHandles {
  renderer: ViewportRenderer | null;
  /** Why there is no renderer, when creating one failed. */
  error: string | null;
}

/** The scene a first visit opens with: the presets' default, else the editor's own small scene. */
export function firstVisitScene(): SceneDocument {
  return structuredClone(getPreset(DEFAULT_PRESET_ID)?.document ?? defaultScene(CATALOG));
}

type BrowserStorage = KeyValueStorage & MarkerStorage & SyncStorage;

export function createEditor(options: { storage?: AsyncStorage; kv?: BrowserStorage | null } = {}): Editor {
  const storage: AsyncStorage = options.storage ?? {
    get: (k) => idbGet(k),
    set: (k, v) => idbSet(k, v),
    update: (k, fn) => idbUpdate(k, fn),
  };
  const kv = options.kv === undefined ? safeLocalStorage() : options.kv;
  const first = firstVisitScene();
  const docs = createDocumentStore(first, CATALOG);
  const view = createStore<ViewHandles>()(() => ({ renderer: null, error: null }));
  const crashGuard = createCrashGuard(kv);
  const faults = createShaderFaults();
  const playback = createPlayback();
  const animator = createAnimator(docs, playback, view);
  // The live view compiles with or without a renderer, so problems show even where WebGL is missing.
  const live = createLiveView(
    docs,
    {
      setScene: (result, doc) => {
        const r = view.getState().renderer;
        if (r) showScene(r, crashGuard, result, doc, animator.frameOf(doc));
      },
      updateParams: (doc) => view.getState().renderer?.updateParams(animator.frameOf(doc)),
    },
    (doc, o) => faults.apply(compileGraph(doc, o)),
  );
  return {
    docs,
    ui: createUiStore(kv),
    autosave: createAutosave(docs, storage, CATALOG, { lastEdit: kv }),
    library: createLibrary(storage),
    canvasActions: {
      frameAll: () => {},
      center: () => ({ x: 0, y: 0 }),
      view: () => ({ x: -400, y: -300, width: 800, height: 600 }),
      reveal: () => {},
      sizes: () => new Map(),
    },
    live,
    view,
    thumbnails: new Map(),
    thumbnailCache: createThumbnailCache(storage),
    crashGuard,
    faults,
    reproducible: new WeakSet([first]),
    playback,
    animator,
  };
}

/**
 * Hands a compiled scene to the renderer, armed against a crash while it is first drawn; `shown` is
 * the document at the timeline's playhead (its uniforms), `doc` the one the crash guard keeps.
 */
export function showScene(
  renderer: ViewportRenderer,
  guard: CrashGuard,
  result: CompileResult,
  doc: SceneDocument,
  shown: SceneDocument = doc,
): void {
  guard.arm(doc);
  // A shader the driver rejects draws nothing new: the proven one stays.
  if (!renderer.setScene(result, shown)) guard.disarm();
}

function safeLocalStorage(): BrowserStorage | null {
  try {
    return window.localStorage;
  } catch {
    return null;
  }
}

/**
 * Brings back the last autosaved scene (in safe mode, when a page died while drawing), then opens a
 * share link from the URL hash on top of it (as an undoable step, and with the restored work kept as
 * a draft). A bad link changes nothing.
 */
export async function bootEditor(editor: Editor, hash: string): Promise<void> {
  const [restored, leftover] = await Promise.all([editor.autosave.restore(), editor.crashGuard.takeLeftover()]);
  const start = leftover ? await crashedScene(editor, leftover, restored) : restored;
  if (start) editor.docs.getState().replaceDocument(start, { undoable: false });
  editor.live.compileNow();
  void editor.library.load();
  void editor.autosave.drafts.load();
  openShareHash(editor, hash);
}

/**
 * A page died while drawing: open in safe mode, with the scene it was drawing when that is newer
 * than the autosave (the marker is written synchronously, the autosave a moment later). That scene
 * becomes this tab's and so the autosave; the saved scene it replaces may be another tab's work, so
 * it is kept as a draft first.
 */
async function crashedScene(
  editor: Editor,
  marker: DrawingMarker,
  restored: SceneDocument | null,
): Promise<SceneDocument | null> {
  editor.ui.getState().setSafeMode(true);
  const savedAt = editor.autosave.state.getState().lastSavedAt ?? 0;
  const fromMarker = marker.text ? parseSaved(marker.text, CATALOG) : null;
  if (!fromMarker?.ok || (restored && marker.at < savedAt)) return restored;
  if (restored) await keepSavedAsDraft(editor, restored, fromMarker.value);
  return fromMarker.value;
}

/** Keeps the saved scene as a 'crash' draft unless the crashed scene is the same. */
async function keepSavedAsDraft(
  editor: Editor,
  saved: SceneDocument,
  crashed: SceneDocument,
  now = Date.now(),
): Promise<void> {
  const text = serializeForSave(saved);
  if (text === serializeForSave(crashed)) return;
  try {
    await editor.autosave.drafts.put({
      id: `crash-${now.toString(36)}`,
      name: saved.name ?? '',
      text,
      savedAt: now,
      reason: 'crash',
    });
  } catch {
    editor.ui
      .getState()
      .toast(
        'The saved scene could not be kept under Drafts (browser storage refused it); the next autosave replaces it with the scene opened now.',
        'error',
      );
  }
}

/**
 * Opens the scene of a share link (as an undoable step, the work it replaces kept as a draft); a bad
 * or oversized link changes nothing.
 */
export function openShareHash(editor: Editor, hash: string): void {
  const shared = decodeShareHash(hash, CATALOG);
  if (!shared) return;
  if (shared.ok) {
    const { keptDraft } = openOver(editor, shared.value);
    editor.ui
      .getState()
      .toast(
        keptDraft
          ? 'Opened the shared scene. Your previous work is kept under Drafts, and Undo returns to it.'
          : 'Opened the shared scene. Undo returns to your previous work.',
      );
  } else {
    editor.ui.getState().showImportErrors('The share link', formatDiagnostics(shared.errors).split('\n'));
  }
}
