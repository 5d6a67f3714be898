import { useRef } from 'react';
import { useEditor, useSlice } from '../useEditor';
import { importFile, newScene, saveToFile } from '../actions';
import { SaveStatus } from './SaveStatus';

/** The top bar: file actions, history, presets and export, and the save status. */
export function Toolbar() {
  const editor = useEditor();
  const { docs, ui } = editor;
  const canUndo = useSlice(docs.temporal, (s) => s.pastStates.length > 0);
  const canRedo = useSlice(docs.temporal, (s) => s.futureStates.length > 0);
  const name = useSlice(docs, (s) => s.doc.name);
  const drafts = useSlice(editor.autosave.drafts.state, (s) => s.drafts.length);
  const fileInput = useRef<HTMLInputElement>(null);
  return (
    <header className="sg-toolbar" role="toolbar" aria-label="Editor">
      <span className="sg-brand">sdfgraph</span>
      <span className="sg-scene-name" title={name || 'Untitled'}>
        {name || 'Untitled'}
      </span>
      <div className="sg-toolbar-group">
        <button type="button" onClick={() => newScene(editor)} title="Start an empty scene (undoable)">
          New
        </button>
        <button type="button" onClick={() => fileInput.current?.click()} title="Open a .sdfgraph.json file (Ctrl+O)">
          Open
        </button>
        <button
          type="button"
          onClick={() => saveToFile(editor)}
          title="Save the scene as a .sdfgraph.json file (Ctrl+S)"
        >
          Save
        </button>
        <button
          type="button"
          onClick={() => ui.getState().openDialog('share')}
          title="Make a link that opens this scene"
        >
          Share
        </button>
        <button type="button" onClick={() => ui.getState().openDialog('presets')} title="Browse the preset scenes">
          Presets
        </button>
        {drafts > 0 && (
          <button
            type="button"
            onClick={() => ui.getState().openDialog('drafts')}
            title="Versions of the scene kept aside so that nothing is lost (save conflicts, scenes opened over your work, a saved scene that did not open)"
          >
            Drafts ({drafts})
          </button>
        )}
      </div>
      <div className="sg-toolbar-group">
        <button type="button" disabled={!canUndo} onClick={() => docs.getState().undo()} title="Undo (Ctrl+Z)">
          Undo
        </button>
        <button type="button" disabled={!canRedo} onClick={() => docs.getState().redo()} title="Redo (Shift+Ctrl+Z)">
          Redo
        </button>
      </div>
      <div className="sg-toolbar-group">
        <button
          type="button"
          onClick={() => ui.getState().openDialog('export')}
          title="Export the current view as a PNG image"
        >
          Export PNG
        </button>
        <button
          type="button"
          onClick={() => ui.getState().openDialog('video')}
          title="Export the animation (keyframes and Time nodes) as a WebM or MP4 video, or as PNG frames"
        >
          Export video
        </button>
        <button
          type="button"
          onClick={() => ui.getState().openDialog('mesh')}
          title="Export the scene as a mesh (STL, OBJ, PLY or glTF) for printing or other 3D tools"
        >
          Export mesh
        </button>
        <button type="button" onClick={() => ui.getState().openDialog('help')} title="Keyboard shortcuts (?)">
          Shortcuts
        </button>
      </div>
      <span className="sg-grow" />
      <SaveStatus />
      <input
        ref={fileInput}
        type="file"
        accept=".json,application/json"
        hidden
        aria-hidden="true"
        tabIndex={-1}
        onChange={(e) => {
          const f = e.target.files?.[0];
          e.target.value = '';
          if (f) void importFile(editor, f);
        }}
      />
    </header>
  );
}
