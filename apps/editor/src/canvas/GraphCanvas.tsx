import { useCallback, useEffect, useMemo, useRef, useState, type DragEvent } from 'react';
import {
  Background,
  BackgroundVariant,
  Controls,
  ReactFlow,
  useNodesInitialized,
  useReactFlow,
  type Connection,
  type Edge,
  type EdgeChange,
  type FinalConnectionState,
  type IsValidConnection,
  type NodeChange,
  type NodeTypes,
} from '@xyflow/react';
import { definitionIdOf, definitionKind } from '@sdfgraph/graph';
import { useEditor, useSlice } from '../useEditor';
import { connectionProblem } from '../shared/connection';
import { toFlowEdges, toFlowNodes, type SdfFlowNode } from './flowModel';
import { SdfNode } from './SdfNode';
import { CanvasToolbar } from './CanvasToolbar';
import { FRAME_PADDING, READABLE_ZOOM, startViewNodes } from './startView';
import { EmptySceneHint } from '../shared/EmptySceneHint';
import { useProblems } from '../shared/useProblems';
import { insertGroup } from '../actions';
import type { Rect } from './placement';
import { DEFINITION_DRAG_TYPE, GROUP_DRAG_TYPE, KIND_DRAG_TYPE, SAVED_DEFINITION_DRAG_TYPE } from '../shared/dragTypes';
import { addBundleInstance } from '../definitionActions';
import { currentCatalog, useScope } from '../shared/useScope';
import { Breadcrumbs } from './Breadcrumbs';
import { problemsIn } from '../store/scope';

const nodeTypes: NodeTypes = { sdf: SdfNode };
/** What the palette drags onto the canvas: a kind, a definition of the scene or of the library, an older group. */
const DROPPABLE = [KIND_DRAG_TYPE, DEFINITION_DRAG_TYPE, SAVED_DEFINITION_DRAG_TYPE, GROUP_DRAG_TYPE];

type Size = { width: number; height: number };

/** The node graph: nodes and wires drawn from the document store, every edit sent back to it. */
export function GraphCanvas() {
  const editor = useEditor();
  const { docs, ui } = editor;
  // The open graph: the scene's own, or the graph inside an open definition.
  const { graph: doc, catalog, path } = useScope();
  const selection = useSlice(docs, (s) => s.selection);
  const selectedEdges = useSlice(docs, (s) => s.selectedEdges);
  const allProblems = useProblems();
  const root = useSlice(docs, (s) => s.doc);
  const problems = useMemo(() => problemsIn(allProblems, root, path), [allProblems, root, path]);
  const [measured, setMeasured] = useState<Map<string, Size>>(() => new Map());
  const flow = useReactFlow();
  const wrapper = useRef<HTMLDivElement>(null);

  // The last nodes and edges built: unchanged ones are handed over as the same objects (see toFlowNodes).
  const built = useRef<{ nodes: SdfFlowNode[]; edges: Edge[] }>({ nodes: [], edges: [] });
  const nodes = useMemo(
    () => (built.current.nodes = toFlowNodes(doc, catalog, selection, problems, measured, built.current.nodes)),
    [doc, catalog, selection, problems, measured],
  );
  const edges = useMemo(
    () => (built.current.edges = toFlowEdges(doc, catalog, selectedEdges, built.current.edges)),
    [doc, catalog, selectedEdges],
  );

  useEffect(() => {
    editor.canvasActions.frameAll = () => void flow.fitView({ padding: 0.15, maxZoom: 1.1, duration: 200 });
    editor.canvasActions.center = () => {
      const r = wrapper.current?.getBoundingClientRect();
      return r ? flow.screenToFlowPosition({ x: r.left + r.width / 2, y: r.top + r.height / 2 }) : { x: 0, y: 0 };
    };
    editor.canvasActions.view = () => visibleFlowRect(wrapper.current, flow.screenToFlowPosition);
    // Zooms out just enough to show every node and `r` (never in: the user chose the zoom).
    editor.canvasActions.reveal = (r) => {
      const all = [
        r,
        ...flow
          .getNodes()
          .map((n) => ({ ...n.position, width: n.measured?.width ?? 0, height: n.measured?.height ?? 0 })),
      ];
      const x = Math.min(...all.map((b) => b.x));
      const y = Math.min(...all.map((b) => b.y));
      const width = Math.max(...all.map((b) => b.x + b.width)) - x;
      const height = Math.max(...all.map((b) => b.y + b.height)) - y;
      void flow.fitBounds({ x, y, width, height }, { padding: 0.12, duration: 0 });
    };
    editor.canvasActions.sizes = () => new Map(measured);
  }, [editor, flow, measured]);

  // Opening or leaving a definition shows a different graph: frame it once its nodes are drawn.
  const scopeKey = path.join('/');
  const shownScope = useRef(scopeKey);
  useEffect(() => {
    if (shownScope.current === scopeKey) return;
    shownScope.current = scopeKey;
    const raf = requestAnimationFrame(() => void flow.fitView({ padding: 0.15, maxZoom: 1.1 }));
    return () => cancelAnimationFrame(raf);
  }, [scopeKey, flow]);

  // The first view: readable node text (READABLE_ZOOM or closer) around the Scene Output, or the whole
  // graph where it fits at that zoom. Runs once the nodes have their measured sizes.
  const nodesMeasured = useNodesInitialized();
  const framed = useRef(false);
  useEffect(() => {
    const el = wrapper.current;
    if (!nodesMeasured || framed.current || !el) return;
    framed.current = true;
    const boxes = new Map(
      flow
        .getNodes()
        .map((n) => [n.id, { ...n.position, width: n.measured?.width ?? 0, height: n.measured?.height ?? 0 }]),
    );
    const ids = startViewNodes(docs.getState().doc, boxes, { width: el.clientWidth, height: el.clientHeight });
    void flow.fitView({
      nodes: ids.map((id) => ({ id })),
      padding: FRAME_PADDING,
      minZoom: READABLE_ZOOM,
      maxZoom: 1.1,
    });
  }, [nodesMeasured, flow, docs]);

  const onNodesChange = useCallback(
    (changes: NodeChange<SdfFlowNode>[]) => {
      const positions = new Map<string, { x: number; y: number }>();
      let sel: string[] | null = null;
      let sizes: Map<string, Size> | null = null;
      for (const c of changes) {
        if (c.type === 'position' && c.position)
          positions.set(c.id, { x: Math.round(c.position.x), y: Math.round(c.position.y) });
        else if (c.type === 'select') {
          sel ??= [...docs.getState().selection];
          if (c.selected && !sel.includes(c.id)) sel.push(c.id);
          if (!c.selected) sel = sel.filter((id) => id !== c.id);
        } else if (c.type === 'dimensions' && c.dimensions) {
          sizes ??= new Map(measured);
          sizes.set(c.id, { width: c.dimensions.width, height: c.dimensions.height });
        }
      }
      if (positions.size) docs.getState().moveNodes(positions);
      if (sel) docs.getState().select(sel, docs.getState().selectedEdges);
      if (sizes) setMeasured(sizes);
    },
    [docs, measured],
  );

  const onEdgesChange = useCallback(
    (changes: EdgeChange[]) => {
      let sel: string[] | null = null;
      for (const c of changes) {
        if (c.type !== 'select') continue;
        sel ??= [...docs.getState().selectedEdges];
        if (c.selected && !sel.includes(c.id)) sel.push(c.id);
        if (!c.selected) sel = sel.filter((id) => id !== c.id);
      }
      if (sel) docs.getState().select(docs.getState().selection, sel);
    },
    [docs],
  );

  const refs = (
    c: Connection | { source: string; target: string; sourceHandle?: string | null; targetHandle?: string | null },
  ) => ({
    from: { node: c.source, port: c.sourceHandle ?? 'out' },
    to: { node: c.target, port: c.targetHandle ?? '' },
  });

  const isValidConnection: IsValidConnection = useCallback(
    (c) => {
      const { from, to } = refs(c);
      return connectionProblem(docs.getState().graph, currentCatalog(editor), from, to) === null;
    },
    [docs, editor],
  );

  const onConnect = useCallback(
    (c: Connection) => {
      const { from, to } = refs(c);
      const reason = docs.getState().connect(from, to);
      if (reason) ui.getState().toast(reason, 'error');
    },
    [docs, ui],
  );

  const onConnectEnd = useCallback(
    (_: MouseEvent | TouchEvent, state: FinalConnectionState) => {
      if (state.isValid !== false || !state.fromHandle || !state.toHandle) return;
      const [a, b] =
        state.fromHandle.type === 'source' ? [state.fromHandle, state.toHandle] : [state.toHandle, state.fromHandle];
      const reason = connectionProblem(
        docs.getState().graph,
        currentCatalog(editor),
        { node: a.nodeId, port: a.id ?? 'out' },
        { node: b.nodeId, port: b.id ?? '' },
      );
      if (reason) ui.getState().toast(`Connection refused: ${reason}`, 'error');
    },
    [docs, ui, editor],
  );

  const onDragOver = useCallback((e: DragEvent) => {
    if (DROPPABLE.some((t) => e.dataTransfer.types.includes(t))) {
      e.preventDefault();
      e.dataTransfer.dropEffect = 'copy';
    }
  }, []);

  const onDrop = useCallback(
    (e: DragEvent) => {
      const defId = e.dataTransfer.getData(DEFINITION_DRAG_TYPE);
      const kind = e.dataTransfer.getData(KIND_DRAG_TYPE) || (defId && definitionKind(defId));
      const groupId = e.dataTransfer.getData(GROUP_DRAG_TYPE);
      const savedKey = e.dataTransfer.getData(SAVED_DEFINITION_DRAG_TYPE);
      if (!kind && !groupId && !savedKey) return;
      e.preventDefault();
      e.stopPropagation();
      const at = flow.screenToFlowPosition({ x: e.clientX, y: e.clientY });
      if (kind) {
        const r = docs.getState().addNode(kind, { x: Math.round(at.x - 70), y: Math.round(at.y - 20) });
        if ('reason' in r) ui.getState().toast(r.reason, 'error');
        return;
      }
      const saved = editor.library.state.getState().definitions.find((d) => d.key === savedKey);
      if (saved) return addBundleInstance(editor, saved, at);
      const group = editor.library.state.getState().groups.find((g) => g.id === groupId);
      if (group) insertGroup(editor, group, at);
    },
    [docs, ui, flow, editor],
  );

  return (
    <div className="sg-canvas" ref={wrapper} onDragOver={onDragOver} onDrop={onDrop} data-testid="graph-canvas">
      <ReactFlow
        nodes={nodes}
        edges={edges}
        nodeTypes={nodeTypes}
        onNodesChange={onNodesChange}
        onEdgesChange={onEdgesChange}
        onConnect={onConnect}
        onConnectEnd={onConnectEnd}
        isValidConnection={isValidConnection}
        onNodeDragStart={() => docs.getState().beginGesture()}
        onNodeDragStop={() => docs.getState().endGesture()}
        onSelectionDragStart={() => docs.getState().beginGesture()}
        onSelectionDragStop={() => docs.getState().endGesture()}
        onPaneClick={() => docs.getState().select([])}
        onNodeDoubleClick={(_, n) => {
          const id = definitionIdOf(n.data.node.kind);
          if (id) docs.getState().openDefinition(id);
        }}
        deleteKeyCode={null}
        selectionKeyCode={null}
        multiSelectionKeyCode={['Shift', 'Meta', 'Control']}
        selectionOnDrag
        panOnDrag={[1, 2]}
        panActivationKeyCode="Space"
        connectionRadius={22}
        minZoom={0.15}
        maxZoom={2.5}
        colorMode="dark"
        defaultEdgeOptions={{ interactionWidth: 14 }}
      >
        <Background variant={BackgroundVariant.Dots} gap={20} size={1.2} color="#2c313a" />
        <Controls showInteractive={false} position="bottom-left" />
      </ReactFlow>
      <CanvasToolbar />
      <Breadcrumbs />
      <EmptySceneHint place="canvas" />
    </div>
  );
}

/** Margin kept between a placed node and the edge of what is visible, in screen pixels. */
const VIEW_MARGIN = 12;

/**
 * The canvas area the user can see and reach, in flow coordinates: the canvas element less the
 * toolbar over its top and the zoom controls in its bottom-left corner (which would hide a handle
 * and take its clicks), less a margin.
 */
function visibleFlowRect(
  el: HTMLElement | null,
  toFlow: (p: { x: number; y: number }) => { x: number; y: number },
): Rect {
  if (!el) return { x: -400, y: -300, width: 800, height: 600 };
  const r = el.getBoundingClientRect();
  let top = r.top;
  let left = r.left;
  const bar = el.querySelector('.sg-canvas-bar')?.getBoundingClientRect();
  if (bar && bar.height > 0) top = Math.max(top, bar.bottom);
  const controls = el.querySelector('.react-flow__controls')?.getBoundingClientRect();
  if (controls && controls.width > 0) left = Math.max(left, controls.right);
  const a = toFlow({ x: left + VIEW_MARGIN, y: top + VIEW_MARGIN });
  const b = toFlow({
    x: Math.max(left + VIEW_MARGIN, r.right - VIEW_MARGIN),
    y: Math.max(top + VIEW_MARGIN, r.bottom - VIEW_MARGIN),
  });
  return { x: a.x, y: a.y, width: b.x - a.x, height: b.y - a.y };
}
