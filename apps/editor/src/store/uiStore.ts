import { createStore, type StoreApi } from 'zustand/vanilla';
import type { Target } from '@sdfgraph/compiler';

/** Sizes of the resizable panels, in CSS pixels. */
export interface Layout {
  paletteWidth: number;
  rightWidth: number;
  viewportHeight: number;
  bottomHeight: number;
}

export type BottomTab = 'code' | 'problems' | 'timeline';
export type RightTab = 'inspector' | 'render' | 'lights';
export type Dialog =
  null | 'presets' | 'group' | 'export' | 'video' | 'mesh' | 'share' | 'import-errors' | 'help' | 'drafts';

/** A short message shown in the corner (a refused connection, a copied link, a failed paste). */
export interface Toast {
  id: number;
  kind: 'info' | 'error';
  text: string;
}

export interface UiState {
  layout: Layout;
  bottomTab: BottomTab;
  rightTab: RightTab;
  codeTarget: Target;
  codeBake: boolean;
  dialog: Dialog;
  /** Problems of the last refused import, listed in the import dialog. */
  importErrors: { source: string; lines: string[] };
  toasts: Toast[];
  /**
   * The viewport draws with safe options (see viewOptions) because the page died while drawing
   * last time. Never kept: each load decides afresh.
   */
  safeMode: boolean;
  setSafeMode(on: boolean): void;
  /** Viewer preferences: renderer options that belong to this browser, not to the scene. */
  viewer: Record<string, ViewerValue>;
  setViewerOption(key: string, value: ViewerValue): void;
  setLayout(patch: Partial<Layout>): void;
  setBottomTab(tab: BottomTab): void;
  setRightTab(tab: RightTab): void;
  setCodeTarget(target: Target): void;
  setCodeBake(bake: boolean): void;
  openDialog(dialog: Dialog): void;
  showImportErrors(source: string, lines: string[]): void;
  toast(text: string, kind?: Toast['kind']): void;
  dismissToast(id: number): void;
}

export type ViewerValue = number | boolean | string | [number, number, number];

export const DEFAULT_LAYOUT: Layout = { paletteWidth: 196, rightWidth: 470, viewportHeight: 340, bottomHeight: 230 };

/** Bounds that keep every panel usable whatever was stored. */
export const LAYOUT_LIMITS: Record<keyof Layout, [number, number]> = {
  paletteWidth: [150, 400],
  rightWidth: [320, 900],
  viewportHeight: [160, 900],
  bottomHeight: [90, 700],
};

/** Where the layout is kept between visits. */
export interface KeyValueStorage {
  getItem(key: string): string | null;
  setItem(key: string, value: string): void;
}

const LAYOUT_KEY = 'sdfgraph:layout';
const PERSISTED = ['bottomTab', 'rightTab', 'codeTarget', 'codeBake', 'viewer'] as const;

function clampLayout(l: Partial<Layout>): Layout {
  const out = { ...DEFAULT_LAYOUT };
  for (const k of Object.keys(LAYOUT_LIMITS) as (keyof Layout)[]) {
    const v = l[k];
    if (typeof v === 'number' && Number.isFinite(v))
      out[k] = Math.min(LAYOUT_LIMITS[k][1], Math.max(LAYOUT_LIMITS[k][0], Math.round(v)));
  }
  return out;
}

function readSaved(storage: KeyValueStorage | null): Partial<UiState> {
  try {
    const raw = storage?.getItem(LAYOUT_KEY);
    if (!raw) return {};
    const saved = JSON.parse(raw) as Record<string, unknown>;
    const out: Partial<UiState> = { layout: clampLayout((saved.layout ?? {}) as Partial<Layout>) };
    if (saved.bottomTab === 'code' || saved.bottomTab === 'problems' || saved.bottomTab === 'timeline')
      out.bottomTab = saved.bottomTab;
    if (saved.rightTab === 'inspector' || saved.rightTab === 'render' || saved.rightTab === 'lights')
      out.rightTab = saved.rightTab;
    if (['snippet', 'webgl2', 'webgl1', 'shadertoy'].includes(saved.codeTarget as string))
      out.codeTarget = saved.codeTarget as Target;
    if (typeof saved.codeBake === 'boolean') out.codeBake = saved.codeBake;
    if (saved.viewer && typeof saved.viewer === 'object' && !Array.isArray(saved.viewer))
      out.viewer = saved.viewer as Record<string, ViewerValue>;
    return out;
  } catch {
    return {};
  }
}

let toastSeq = 0;

/**
 * UI state: panel sizes and tabs (kept in `storage` so the layout survives a reload), open dialog,
 * and transient toasts. Pass `storage: null` in tests.
 */
export function createUiStore(storage: KeyValueStorage | null): StoreApi<UiState> {
  const store = createStore<UiState>()((set, get) => ({
    layout: DEFAULT_LAYOUT,
    bottomTab: 'code',
    rightTab: 'inspector',
    codeTarget: 'snippet',
    codeBake: false,
    dialog: null,
    importErrors: { source: '', lines: [] },
    toasts: [],
    safeMode: false,
    viewer: {},
    ...readSaved(storage),
    setSafeMode: (safeMode) => set({ safeMode }),
    setViewerOption: (key, value) => set({ viewer: { ...get().viewer, [key]: value } }),
    setLayout: (patch) => set({ layout: clampLayout({ ...get().layout, ...patch }) }),
    setBottomTab: (bottomTab) => set({ bottomTab }),
    setRightTab: (rightTab) => set({ rightTab }),
    setCodeTarget: (codeTarget) => set({ codeTarget }),
    setCodeBake: (codeBake) => set({ codeBake }),
    openDialog: (dialog) => set({ dialog }),
    showImportErrors: (source, lines) => set({ importErrors: { source, lines }, dialog: 'import-errors' }),
    toast(text, kind = 'info') {
      const id = ++toastSeq;
      set({ toasts: [...get().toasts.slice(-3), { id, kind, text }] });
      setTimeout(() => get().dismissToast(id), kind === 'error' ? 6000 : 3000);
    },
    dismissToast: (id) => set({ toasts: get().toasts.filter((t) => t.id !== id) }),
  }));
  if (storage) {
    store.subscribe((s, prev) => {
      if (s.layout === prev.layout && PERSISTED.every((k) => s[k] === prev[k])) return;
      const saved: Record<string, unknown> = { layout: s.layout };
      for (const k of PERSISTED) saved[k] = s[k];
      try {
        storage.setItem(LAYOUT_KEY, JSON.stringify(saved));
      } catch {
        // Layout is a convenience; a full localStorage must not break editing.
      }
    });
  }
  return store;
}
