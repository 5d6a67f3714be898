import { temporal } from 'zundo';
import { createStore, type StoreApi } from 'zustand/vanilla';
import {
  addNode,
  checkEdit,
  clearRenderOptions,
  connect,
  disconnect,
  moveNodes,
  removeNodes,
  setCamera,
  setLabel,
  setName,
  setParam,
  setRenderOption,
  LIMITS,
  type CameraSettings,
  type Catalog,
  type GraphEdge,
  type ParamValue,
  type PortRef,
  type SceneDocument,
} from '@sdfgraph/graph';
import { edgeKey } from './edgeKey';
import { insertFragment, type Fragment } from './fragment';
import { sizeProblem } from './savedText';

/** What undo/redo tracks: the document only (selection changes are never history entries). */
export interface TrackedState {
  doc: SceneDocument;
}

/** The document being edited plus the current selection, with every graph edit as an action. */
export interface DocumentState extends TrackedState {
  /** Selected node ids, in selection order. */
  selection: string[];
  /** Selected edges, by `edgeKey`. */
  selectedEdges: string[];

  /** Adds a node of `kind` and selects it; returns its id, or the refusal reason. */
  addNode(kind: string, position: { x: number; y: number }): { id: string } | { reason: string };
  /** Removes nodes (the Scene Output stays) and their edges. */
  removeNodes(ids: readonly string[]): void;
  /** Removes the selected nodes and edges. */
  deleteSelection(): void;
  /** Connects two ports; returns null, or the reason the connection is refused. */
  connect(from: PortRef, to: PortRef): string | null;
  disconnect(edge: GraphEdge): void;
  /** Sets a param after checking it against the catalog; returns null or the reason it was refused. */
  setParam(nodeId: string, name: string, value: ParamValue): string | null;
  /** Moves nodes (editor positions). */
  moveNodes(positions: ReadonlyMap<string, { x: number; y: number }>): void;
  /** The edits below return null, or why the edit was refused (the document then stays as it was). */
  setLabel(nodeId: string, label: string): string | null;
  setName(name: string): string | null;
  setCamera(camera: CameraSettings | undefined): string | null;
  setRenderOption(key: string, value: number | boolean | string | [number, number, number]): string | null;
  /** Drops the scene's saved render options (back to the renderer's defaults). */
  clearRenderOptions(): void;
  /** Inserts copied nodes with fresh ids, offset by `offset`, and selects them; returns the id map. */
  insertFragment(fragment: Fragment, offset: { x: number; y: number }): Map<string, string> | string;
  /** Replaces the whole document (open, preset, share link); undoable unless `undoable` is false. */
  replaceDocument(doc: SceneDocument, options?: { undoable?: boolean }): void;

  select(ids: readonly string[], edges?: readonly string[]): void;
  selectAll(): void;

  /**
   * Starts a continuous gesture (slider drag, node drag): edits until `endGesture` make one history
   * entry, so undo returns to the state before the gesture began.
   */
  beginGesture(): void;
  endGesture(): void;
  undo(): void;
  redo(): void;
}

export type DocumentStore = StoreApi<DocumentState> & {
  temporal: StoreApi<import('zundo').TemporalState<TrackedState>>;
};

/** How many undo steps are kept. */
export const HISTORY_LIMIT = 200;

/** Positions stay inside the format's number range (a node dragged or laid out far away is kept at its edge). */
const clampCoordinate = (v: number, old: number) =>
  Number.isFinite(v) ? Math.min(LIMITS.maxAbsNumber, Math.max(-LIMITS.maxAbsNumber, v)) : old;

/**
 * Creates the editor's document store (zustand vanilla + zundo). Every action goes through the pure
 * operations of `@sdfgraph/graph` and then through `checkEdit`, the checks a file gets, for the part
 * of the document it changed; an edit that adds nodes is also held to the file size limit. So the
 * store never holds a document that it could not save and open again.
 */
export function createDocumentStore(initial: SceneDocument, catalog: Catalog): DocumentStore {
  let gestureStart: SceneDocument | null = null;

  /** Takes `doc` if a file holding it would be valid; otherwise returns why not and keeps the old one. */
  const accept = (doc: SceneDocument, touched: readonly string[] = []): string | null => {
    const problems = checkEdit(doc, catalog, touched);
    if (problems.length > 0) return problems[0].message;
    store.setState({ doc });
    return null;
  };

  const store = createStore<DocumentState>()(
    temporal(
      (set, get) => ({
        doc: initial,
        selection: [],
        selectedEdges: [],

        addNode(kind, position) {
          const r = addNode(get().doc, catalog, kind, position);
          if (!r.ok) return { reason: r.reason };
          if (r.doc.nodes.length > LIMITS.nodes)
            return { reason: `A scene holds at most ${LIMITS.nodes.toLocaleString('en')} nodes.` };
          const id = r.doc.nodes[r.doc.nodes.length - 1].id;
          const problem = checkEdit(r.doc, catalog, [id])[0]?.message ?? sizeProblem(r.doc);
          if (problem) return { reason: problem };
          set({ doc: r.doc, selection: [id], selectedEdges: [] });
          return { id };
        },
        removeNodes(ids) {
          const { doc, selection } = get();
          const r = removeNodes(doc, ids);
          if (!r.ok || r.doc.nodes.length === doc.nodes.length) return;
          const left = new Set(r.doc.nodes.map((n) => n.id));
          set({ doc: r.doc, selection: selection.filter((id) => left.has(id)), selectedEdges: [] });
        },
        deleteSelection() {
          const { doc, selection, selectedEdges } = get();
          const gone = new Set(selectedEdges);
          const next = removeNodes(doc, selection);
          if (!next.ok) return;
          const edges = next.doc.edges.filter((e) => !gone.has(edgeKey(e)));
          if (next.doc.nodes.length === doc.nodes.length && edges.length === doc.edges.length) return;
          const kept = selection.filter((id) => id === doc.output);
          set({ doc: { ...next.doc, edges }, selection: kept, selectedEdges: [] });
        },
        connect(from, to) {
          const r = connect(get().doc, catalog, from, to);
          if (!r.ok) return r.reason;
          set({ doc: r.doc });
          return null;
        },
        disconnect(edge) {
          const r = disconnect(get().doc, edge);
          if (r.ok && r.doc.edges.length !== get().doc.edges.length) set({ doc: r.doc, selectedEdges: [] });
        },
        setParam(nodeId, name, value) {
          const r = setParam(get().doc, catalog, nodeId, name, value);
          if (!r.ok) return r.reason;
          return accept(r.doc, [nodeId]);
        },
        moveNodes(positions) {
          if (positions.size === 0) return;
          const doc = get().doc;
          const kept = new Map<string, { x: number; y: number }>();
          for (const n of doc.nodes) {
            const p = positions.get(n.id);
            if (p) kept.set(n.id, { x: clampCoordinate(p.x, n.position.x), y: clampCoordinate(p.y, n.position.y) });
          }
          set({ doc: moveNodes(doc, kept) });
        },
        setLabel(nodeId, label) {
          const r = setLabel(get().doc, nodeId, label);
          if (!r.ok) return r.reason;
          return accept(r.doc, [nodeId]);
        },
        setName(name) {
          return accept(setName(get().doc, name));
        },
        setCamera(camera) {
          return accept(setCamera(get().doc, camera));
        },
        setRenderOption(key, value) {
          return accept(setRenderOption(get().doc, key, value));
        },
        clearRenderOptions() {
          const doc = get().doc;
          if (doc.render) set({ doc: clearRenderOptions(doc) });
        },
        insertFragment(fragment, offset) {
          const r = insertFragment(get().doc, catalog, fragment, offset);
          if (typeof r === 'string') return r;
          const tooLarge = sizeProblem(r.doc);
          if (tooLarge) return `The paste was refused. ${tooLarge}`;
          set({ doc: r.doc, selection: [...r.ids.values()], selectedEdges: [] });
          return r.ids;
        },
        replaceDocument(doc, options = {}) {
          if (options.undoable === false) {
            store.temporal.getState().pause();
            set({ doc, selection: [], selectedEdges: [] });
            store.temporal.getState().resume();
            store.temporal.getState().clear();
          } else set({ doc, selection: [], selectedEdges: [] });
        },

        select(ids, edges = []) {
          set({ selection: [...ids], selectedEdges: [...edges] });
        },
        selectAll() {
          const doc = get().doc;
          set({ selection: doc.nodes.map((n) => n.id), selectedEdges: doc.edges.map(edgeKey) });
        },

        beginGesture() {
          if (gestureStart) return;
          gestureStart = get().doc;
          store.temporal.getState().pause();
        },
        endGesture() {
          const start = gestureStart;
          if (!start) return;
          gestureStart = null;
          const t = store.temporal.getState();
          t.resume();
          // While paused, zundo recorded nothing; one entry holding the pre-gesture document makes the
          // whole gesture a single undo step.
          if (get().doc !== start) {
            store.temporal.setState({
              pastStates: [...t.pastStates, { doc: start }].slice(-HISTORY_LIMIT),
              futureStates: [],
            });
          }
        },
        undo() {
          if (gestureStart) get().endGesture();
          store.temporal.getState().undo();
          pruneSelection();
        },
        redo() {
          store.temporal.getState().redo();
          pruneSelection();
        },
      }),
      {
        partialize: (s): TrackedState => ({ doc: s.doc }),
        equality: (a, b) => a.doc === b.doc,
        limit: HISTORY_LIMIT,
      },
    ),
  ) as DocumentStore;

  function pruneSelection() {
    const { doc, selection, selectedEdges } = store.getState();
    const nodes = new Set(doc.nodes.map((n) => n.id));
    const edges = new Set(doc.edges.map(edgeKey));
    const sel = selection.filter((id) => nodes.has(id));
    const se = selectedEdges.filter((k) => edges.has(k));
    if (sel.length !== selection.length || se.length !== selectedEdges.length) {
      store.temporal.getState().pause();
      store.setState({ selection: sel, selectedEdges: se });
      store.temporal.getState().resume();
    }
  }

  return store;
}
