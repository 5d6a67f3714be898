import { useEditor, useSlice } from '../useEditor';
import { deleteSelection, duplicateSelection, layoutGraph } from '../actions';

/** Buttons over the canvas for the graph actions that also have shortcuts. */
export function CanvasToolbar() {
  const editor = useEditor();
  const count = useSlice(editor.docs, (s) => s.selection.length + s.selectedEdges.length);
  const nodeCount = useSlice(editor.docs, (s) => s.selection.filter((id) => id !== s.graph.output).length);
  return (
    <div className="sg-canvas-bar" role="toolbar" aria-label="Graph">
      <button type="button" onClick={() => editor.canvasActions.frameAll()} title="Frame all nodes (F)">
        Frame all
      </button>
      <button type="button" onClick={() => layoutGraph(editor)} title="Arrange the graph left to right (L)">
        Auto-layout
      </button>
      <span className="sg-sep" />
      <button
        type="button"
        disabled={nodeCount === 0}
        onClick={() => duplicateSelection(editor)}
        title="Duplicate the selected nodes (Ctrl+D)"
      >
        Duplicate
      </button>
      <button
        type="button"
        disabled={count === 0}
        onClick={() => deleteSelection(editor)}
        title="Delete the selection (Delete)"
      >
        Delete
      </button>
      <button
        type="button"
        disabled={nodeCount === 0}
        onClick={() => editor.ui.getState().openDialog('group')}
        title="Make a reusable node from the selected nodes: they become one node you can edit in one place (Ctrl+G)"
      >
        Make definition
      </button>
      <span className="sg-canvas-hint">Drag: box-select · Right/middle drag or Space: pan · Wheel: zoom</span>
    </div>
  );
}
