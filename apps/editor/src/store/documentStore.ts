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
  type Animation,
  type Light,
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
import { prunePath, scopeCatalog, viewOf, writeBack } from './scope';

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
  /** The definitions open on the canvas, outermost first ([] = the scene's own graph). Not undo history. */
  path: string[];
  /**
   * The graph the canvas shows and the graph edits below change: `doc` itself at the top, else the open
   * definition's graph as a document (see scope.ts). Selection ids are ids in this graph.
   */
  graph: SceneDocument;
  /** Opens definition `id` (an instance's kind) inside the current graph; clears the selection. */
  openDefinition(id: string): void;
  /** Goes back up to `depth` open definitions (0 = the scene). */
  closeDefinition(depth: number): void;
  /**
   * Takes `doc`, made from the current document by a pure operation (definition edits), after the
   * checks every edit gets (`touched`: the scene nodes it added or changed); returns null or why not.
   */
  applyDocument(doc: SceneDocument, touched?: readonly string[]): string | null;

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
  /** Replaces the `animation` block (the timeline's edits, built with the graph's animation ops; undefined drops it). */
  setAnimation(animation: Animation | undefined): string | null;
  /** Replaces the scene's `lights` (the Lights panel and the viewport's light handles; [] or undefined drops them). */
  setLights(lights: Light[] | undefined): string | null;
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
  /** As `accept`, for `graph`: an edited copy of the open graph (the scene's, or a definition's). */
  const acceptGraph = (graph: SceneDocument, touched: readonly string[]): string | null => {
    const { root, inside } = put(graph);
    // Definitions are checked whole (validateGraph checks them for any document that has them).
    return accept(root, inside ? [] : touched);
  };
  /** The catalog of the graph being edited (instance kinds, and a definition's inner kinds). */
  const kinds = () => scopeCatalog(catalog, store.getState().doc, store.getState().path);
  /** The scene with `graph` (an edited copy of the open graph) in its place. */
  const put = (graph: SceneDocument) => {
    const { doc, path } = store.getState();
    return { root: writeBack(doc, path, graph), inside: path.length > 0 };
  };
  /** The state after an edit of the open graph: the scene written back, and the open graph's new view. */
  const edited = (graph: SceneDocument) => {
    const doc = put(graph).root;
    return { doc, graph: viewOf(doc, store.getState().path) };
  };

  const store = createStore<DocumentState>()(
    temporal(
      (set, get) => ({
        doc: initial,
        selection: [],
        selectedEdges: [],
        path: [],
        graph: initial,

        addNode(kind, position) {
          const r = addNode(get().graph, kinds(), kind, position);
          if (!r.ok) return { reason: r.reason };
          if (r.doc.nodes.length > LIMITS.nodes)
            return { reason: `A scene holds at most ${LIMITS.nodes.toLocaleString('en')} nodes.` };
          const id = r.doc.nodes[r.doc.nodes.length - 1].id;
          const { root, inside } = put(r.doc);
          const problem = checkEdit(root, catalog, inside ? [] : [id])[0]?.message ?? sizeProblem(root);
          if (problem) return { reason: problem };
          set({ ...edited(r.doc), selection: [id], selectedEdges: [] });
          return { id };
        },
        removeNodes(ids) {
          const { graph: doc, selection } = get();
          const r = removeNodes(doc, ids);
          if (!r.ok || r.doc.nodes.length === doc.nodes.length) return;
          const left = new Set(r.doc.nodes.map((n) => n.id));
          set({ ...edited(r.doc), selection: selection.filter((id) => left.has(id)), selectedEdges: [] });
        },
        deleteSelection() {
          const { graph: doc, selection, selectedEdges } = get();
          const gone = new Set(selectedEdges);
          const next = removeNodes(doc, selection);
          if (!next.ok) return;
          const edges = next.doc.edges.filter((e) => !gone.has(edgeKey(e)));
          if (next.doc.nodes.length === doc.nodes.length && edges.length === doc.edges.length) return;
          const kept = selection.filter((id) => id === doc.output);
          set({ ...edited({ ...next.doc, edges }), selection: kept, selectedEdges: [] });
        },
        connect(from, to) {
          const r = connect(get().graph, kinds(), from, to);
          if (!r.ok) return r.reason;
          set(edited(r.doc));
          return null;
        },
        disconnect(edge) {
          const r = disconnect(get().graph, edge);
          if (r.ok && r.doc.edges.length !== get().graph.edges.length) set({ ...edited(r.doc), selectedEdges: [] });
        },
        setParam(nodeId, name, value) {
          const r = setParam(get().graph, kinds(), nodeId, name, value);
          if (!r.ok) return r.reason;
          return acceptGraph(r.doc, [nodeId]);
        },
        moveNodes(positions) {
          if (positions.size === 0) return;
          const doc = get().graph;
          const kept = new Map<string, { x: number; y: number }>();
          for (const n of doc.nodes) {
            const p = positions.get(n.id);
            if (p) kept.set(n.id, { x: clampCoordinate(p.x, n.position.x), y: clampCoordinate(p.y, n.position.y) });
          }
          set(edited(moveNodes(doc, kept)));
        },
        setLabel(nodeId, label) {
          const r = setLabel(get().graph, nodeId, label);
          if (!r.ok) return r.reason;
          return acceptGraph(r.doc, [nodeId]);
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
        setLights(lights) {
          const { lights: _old, ...rest } = get().doc;
          return accept(lights && lights.length > 0 ? { ...rest, lights } : rest);
        },
        setAnimation(animation) {
          const { animation: _old, ...rest } = get().doc;
          return accept(animation ? { ...rest, animation } : rest);
        },
        insertFragment(fragment, offset) {
          const r = insertFragment(get().graph, kinds(), fragment, offset);
          if (typeof r === 'string') return r;
          const tooLarge = sizeProblem(put(r.doc).root);
          if (tooLarge) return `The paste was refused. ${tooLarge}`;
          set({ ...edited(r.doc), selection: [...r.ids.values()], selectedEdges: [] });
          return r.ids;
        },
        replaceDocument(doc, options = {}) {
          if (options.undoable === false) {
            store.temporal.getState().pause();
            set({ doc, graph: doc, path: [], selection: [], selectedEdges: [] });
            store.temporal.getState().resume();
            store.temporal.getState().clear();
          } else set({ doc, graph: doc, path: [], selection: [], selectedEdges: [] });
        },
        openDefinition(id) {
          const { doc, path } = get();
          const next = prunePath(doc, [...path, id]);
          if (next.length === path.length + 1)
            set({ path: next, graph: viewOf(doc, next), selection: [], selectedEdges: [] });
        },
        applyDocument(doc, touched = []) {
          const problem = sizeProblem(doc);
          return problem ?? accept(doc, touched);
        },
        closeDefinition(depth) {
          const { doc, path } = get();
          if (depth >= path.length) return;
          const next = path.slice(0, Math.max(0, depth));
          set({ path: next, graph: viewOf(doc, next), selection: [], selectedEdges: [] });
        },

        select(ids, edges = []) {
          set({ selection: [...ids], selectedEdges: [...edges] });
        },
        selectAll() {
          const doc = get().graph;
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

  // Undo, redo and edits by other actions change `doc` alone: the open graph follows it here, and a
  // definition that went away (undo of its making) closes.
  store.subscribe((s) => {
    const path = prunePath(s.doc, s.path);
    const graph = viewOf(s.doc, path);
    if (graph !== s.graph || path.length !== s.path.length) store.setState({ graph, path });
  });

  function pruneSelection() {
    const { graph: doc, selection, selectedEdges } = store.getState();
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
