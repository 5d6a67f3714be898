import { definitionKind } from '@sdfgraph/graph';
import { useEditor } from '../useEditor';
import { addNodeAtCenter } from '../actions';
import type { Editor } from '../editor';
import { addGlslDefinition } from '../store/glslEdits';

/** Adds a new GLSL definition to the scene and an instance of it where the user can see it, selected. */
export function addGlslNode(e: Editor): void {
  const r = addGlslDefinition(e.docs.getState().doc);
  const reason = r.ok ? e.docs.getState().applyDocument(r.doc) : r.reason;
  if (reason || !r.ok) return void e.ui.getState().toast(reason ?? 'The GLSL node could not be added.', 'error');
  addNodeAtCenter(e, definitionKind(r.id));
}

/** The palette's "New GLSL node" entry (in the Custom section): a node whose distance the user writes. */
export function NewGlslNodeButton() {
  const editor = useEditor();
  return (
    <button
      type="button"
      className="sg-small"
      onClick={() => addGlslNode(editor)}
      title="A node whose distance function you write in GLSL: float f(vec3 p)"
    >
      New GLSL node
    </button>
  );
}
