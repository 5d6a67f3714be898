import { useMemo, useState } from 'react';
import { useEditor } from '../useEditor';
import { extractFragment } from '../store/fragment';
import { currentCatalog } from '../shared/useScope';
import { freshParamName } from '../store/definitionEdits';
import { makeDefinition, type ExposedChoice } from '../definitionActions';
import { Modal } from '../shared/Modal';

/** The float, vec3 and colour params of the selected nodes, each with a free name for the instance. */
function exposable(editor: ReturnType<typeof useEditor>): ExposedChoice[] {
  const { graph, selection } = editor.docs.getState();
  const catalog = currentCatalog(editor);
  const out: ExposedChoice[] = [];
  for (const n of extractFragment(graph, selection).nodes)
    for (const p of catalog.get(n.kind)?.params ?? [])
      if (p.type === 'float' || p.type === 'vec3' || p.type === 'color')
        out.push({
          node: n.id,
          param: p.name,
          name: freshParamName(
            out.map((c) => c.name),
            p.name,
          ),
        });
  return out;
}

/**
 * Make definition (Ctrl+G): the selected nodes become a definition of the scene, named here, and are
 * replaced by one instance of it; the params ticked here show on every instance's inspector.
 */
export function GroupDialog() {
  const editor = useEditor();
  const count = useMemo(() => {
    const { graph, selection } = editor.docs.getState();
    return extractFragment(graph, selection).nodes.length;
  }, [editor]);
  const candidates = useMemo(() => exposable(editor), [editor]);
  const [name, setName] = useState('My node');
  const [chosen, setChosen] = useState<Record<string, string | undefined>>({});
  const [problem, setProblem] = useState<string | null>(null);
  const close = () => editor.ui.getState().openDialog(null);
  const save = () => {
    const exposed = candidates.flatMap((c) => {
      const as = chosen[`${c.node}.${c.param}`];
      return as === undefined ? [] : [{ ...c, name: as.trim() }];
    });
    const reason = makeDefinition(editor, name, exposed);
    if (reason) return setProblem(reason);
    editor.ui
      .getState()
      .toast(`Made the definition “${name.trim() || 'My node'}”: double-click the new node to edit it.`);
    close();
  };
  return (
    <Modal title="Make definition" onClose={close} wide>
      {count === 0 ? (
        <p>Select one or more nodes (not the output) first.</p>
      ) : (
        <form
          onSubmit={(e) => {
            e.preventDefault();
            save();
          }}
        >
          <p className="sg-muted">
            The {count} selected nodes become a definition saved in this scene, and one node using it takes their place.
            Wires into the selection become its inputs. Editing the definition changes every node that uses it.
          </p>
          <label className="sg-field">
            <span className="sg-field-name">name</span>
            <input type="text" value={name} maxLength={200} onChange={(e) => setName(e.target.value)} autoFocus />
          </label>
          <fieldset className="sg-expose">
            <legend>Exposed params (set on each instance, like a built-in node's params)</legend>
            {candidates.length === 0 && <p className="sg-muted">These nodes have no params to expose.</p>}
            {candidates.map((c) => {
              const key = `${c.node}.${c.param}`;
              const as = chosen[key];
              return (
                <div key={key} className="sg-def-param-head">
                  <label className="sg-check">
                    <input
                      type="checkbox"
                      checked={as !== undefined}
                      onChange={(e) => setChosen({ ...chosen, [key]: e.target.checked ? c.name : undefined })}
                    />
                    <span>
                      {c.node} {c.param}
                    </span>
                  </label>
                  {as !== undefined && (
                    <input
                      type="text"
                      aria-label={`${c.node} ${c.param} exposed name`}
                      value={as}
                      onChange={(e) => setChosen({ ...chosen, [key]: e.target.value })}
                    />
                  )}
                </div>
              );
            })}
          </fieldset>
          {problem && (
            <p className="sg-error-text" role="alert">
              {problem}
            </p>
          )}
          <div className="sg-dialog-actions">
            <button type="submit">Make definition</button>
            <button type="button" onClick={close}>
              Cancel
            </button>
          </div>
        </form>
      )}
    </Modal>
  );
}
