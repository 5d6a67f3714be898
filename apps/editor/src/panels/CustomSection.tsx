import { useRef, type DragEvent, type ReactNode } from 'react';
import { PARAM_KIND, SHAPE_KIND } from '@sdfgraph/graph';
import { useEditor, useSlice } from '../useEditor';
import { addNodeAtCenter, insertGroup } from '../actions';
import {
  addBundleInstance,
  addInstance,
  deleteDefinition,
  exportDefinitionFile,
  importDefinitionFile,
  saveDefinitionToLibrary,
} from '../definitionActions';
import { DEFINITION_DRAG_TYPE, GROUP_DRAG_TYPE, SAVED_DEFINITION_DRAG_TYPE } from '../shared/dragTypes';
import { CATEGORY_COLORS } from '../shared/portStyle';
import { openDefinitionOf } from '../store/scope';
import type { Editor } from '../editor';

/** Adds a Param or Shape Input node that reads `name` to the open definition. */
function addInner(editor: Editor, kind: string, name: string) {
  addNodeAtCenter(editor, kind);
  const { selection, graph } = editor.docs.getState();
  const added = graph.nodes.find((n) => n.id === selection[0]);
  if (added?.kind === kind) editor.docs.getState().setParam(added.id, 'name', name);
}

const drag = (type: string, value: string) => (e: DragEvent) => {
  e.dataTransfer.setData(type, value);
  e.dataTransfer.effectAllowed = 'copy';
};

/**
 * The palette's Custom section: the scene's definitions (click or drag to add an instance), the
 * definitions of the personal library, and groups saved before definitions existed. `actions` are
 * extra buttons beside Import (the custom GLSL node adds its "New" entry there).
 */
export function CustomSection({ query, actions }: { query: string; actions?: ReactNode }) {
  const editor = useEditor();
  const doc = useSlice(editor.docs, (s) => s.doc);
  const path = useSlice(editor.docs, (s) => s.path);
  const open = openDefinitionOf(doc, path);
  const saved = useSlice(editor.library.state, (s) => s.definitions);
  const groups = useSlice(editor.library.state, (s) => s.groups);
  const error = useSlice(editor.library.state, (s) => s.error);
  const file = useRef<HTMLInputElement>(null);
  const q = query.trim().toLowerCase();
  const match = (name: string) => !q || name.toLowerCase().includes(q);
  const defs = (doc.definitions ?? []).filter((d) => match(d.name));
  const shownSaved = saved.filter((d) => match(d.name));
  const shownGroups = groups.filter((g) => match(g.name));
  if (q && defs.length + shownSaved.length + shownGroups.length === 0) return null;
  return (
    <section className="sg-palette-group" aria-label="Custom nodes">
      <h3 style={{ borderLeftColor: CATEGORY_COLORS.custom }}>Custom</h3>
      {error && <p className="sg-error-text">{error}</p>}
      <div className="sg-palette-row sg-custom-actions">
        <button
          type="button"
          className="sg-small"
          onClick={() => file.current?.click()}
          title="Add a definition from a .sdfdef.json file"
        >
          Import definition…
        </button>
        {actions}
        <input
          ref={file}
          type="file"
          accept=".json,application/json"
          hidden
          aria-label="Import definition file"
          onChange={(e) => {
            const f = e.target.files?.[0];
            e.target.value = '';
            if (f) void importDefinitionFile(editor, f);
          }}
        />
      </div>
      {open?.params.map((p) => (
        <button
          key={`param.${p.name}`}
          type="button"
          className="sg-palette-item"
          onClick={() => addInner(editor, PARAM_KIND, p.name)}
          title={`Reads the param “${p.name}” each instance sets`}
        >
          Param: {p.name}
          <span className="sg-palette-meta">
            inside {open.name} · {p.type}
          </span>
        </button>
      ))}
      {open?.shapes.map((name) => (
        <button
          key={`shape.${name}`}
          type="button"
          className="sg-palette-item"
          onClick={() => addInner(editor, SHAPE_KIND, name)}
          title={`The shape wired into each instance's “${name}” input`}
        >
          Shape input: {name}
          <span className="sg-palette-meta">inside {open.name}</span>
        </button>
      ))}
      {defs.length === 0 && shownSaved.length === 0 && shownGroups.length === 0 && (
        <p className="sg-muted sg-pad">Select nodes and choose Make definition (Ctrl+G) to make your own node.</p>
      )}
      {defs.map((d) => (
        <div key={d.id} className="sg-palette-row">
          <button
            type="button"
            className="sg-palette-item"
            draggable
            onDragStart={drag(DEFINITION_DRAG_TYPE, d.id)}
            onClick={() => addInstance(editor, d.id)}
            title={d.doc ?? `Add an instance of ${d.name}`}
          >
            {d.name}
            <span className="sg-palette-meta">
              in this scene{d.params.length ? ` · ${d.params.map((p) => p.name).join(', ')}` : ''}
            </span>
          </button>
          <button
            type="button"
            className="sg-small"
            aria-label={`Save ${d.name} to library`}
            title="Keep in your library"
            onClick={() => void saveDefinitionToLibrary(editor, d.id)}
          >
            ☆
          </button>
          <button
            type="button"
            className="sg-small"
            aria-label={`Export ${d.name}`}
            title="Export to a file"
            onClick={() => exportDefinitionFile(doc, d.id)}
          >
            ⤓
          </button>
          <button
            type="button"
            className="sg-small"
            aria-label={`Delete definition ${d.name}`}
            onClick={() => deleteDefinition(editor, d.id)}
          >
            ✕
          </button>
        </div>
      ))}
      {shownSaved.map((d) => (
        <div key={d.key} className="sg-palette-row">
          <button
            type="button"
            className="sg-palette-item"
            draggable
            onDragStart={drag(SAVED_DEFINITION_DRAG_TYPE, d.key)}
            onClick={() => addBundleInstance(editor, d)}
            title={`From your library: adds the definition to this scene and an instance of it`}
          >
            {d.name}
            <span className="sg-palette-meta">my library</span>
          </button>
          <button
            type="button"
            className="sg-small"
            aria-label={`Remove ${d.name} from library`}
            onClick={() => void editor.library.removeDefinition(d.key)}
          >
            ✕
          </button>
        </div>
      ))}
      {shownGroups.map((g) => (
        <div key={g.id} className="sg-palette-row">
          <button
            type="button"
            className="sg-palette-item"
            draggable
            onDragStart={drag(GROUP_DRAG_TYPE, g.id)}
            onClick={() => insertGroup(editor, g)}
            title={`A group saved earlier: inserting it pastes its ${g.fragment.nodes.length} nodes`}
          >
            {g.name}
            <span className="sg-palette-meta">saved group · {g.fragment.nodes.length} nodes</span>
          </button>
          <button
            type="button"
            className="sg-small"
            aria-label={`Remove group ${g.name}`}
            onClick={() => void editor.library.remove(g.id)}
          >
            ✕
          </button>
        </div>
      ))}
    </section>
  );
}
