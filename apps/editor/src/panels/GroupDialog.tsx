import { useMemo, useState } from 'react';
import { useEditor } from '../useEditor';
import { exposableParams, makeGroup, type ExposedParam } from '../store/library';
import { extractFragment } from '../store/fragment';
import { Modal } from '../shared/Modal';

/** Saves the selected nodes as a reusable group in the user's library, with chosen exposed params. */
export function GroupDialog() {
  const editor = useEditor();
  const { doc, selection } = editor.docs.getState();
  const fragment = useMemo(() => extractFragment(doc, selection), [doc, selection]);
  const candidates = useMemo(() => exposableParams(fragment), [fragment]);
  const [name, setName] = useState('My group');
  const [chosen, setChosen] = useState<Record<string, boolean>>({});
  const close = () => editor.ui.getState().openDialog(null);
  const save = async () => {
    const exposed: ExposedParam[] = candidates.filter((c) => chosen[`${c.node}.${c.param}`]);
    const group = makeGroup(doc, selection, name, exposed);
    await editor.library.add(group);
    editor.library.recordInstance(group, new Map(group.fragment.nodes.map((n) => [n.id, n.id])));
    editor.ui.getState().toast(`Saved the group “${group.name}” to your library (palette → My groups).`);
    close();
  };
  return (
    <Modal title="Make group" onClose={close} wide>
      {fragment.nodes.length === 0 ? (
        <p>Select one or more nodes (not the Scene Output) first.</p>
      ) : (
        <form
          onSubmit={(e) => {
            e.preventDefault();
            void save();
          }}
        >
          <p className="sg-muted">
            {fragment.nodes.length} nodes and {fragment.edges.length} connections are saved in this browser. Inserting
            the group adds ordinary nodes, so scenes using it open anywhere.
          </p>
          <label className="sg-field">
            <span className="sg-field-name">name</span>
            <input type="text" value={name} maxLength={80} onChange={(e) => setName(e.target.value)} autoFocus />
          </label>
          <fieldset className="sg-expose">
            <legend>Exposed params (shown in the inspector when the inserted group is selected)</legend>
            {candidates.length === 0 && <p className="sg-muted">These nodes have no params.</p>}
            {candidates.map((c) => {
              const key = `${c.node}.${c.param}`;
              return (
                <label key={key} className="sg-check">
                  <input
                    type="checkbox"
                    checked={!!chosen[key]}
                    onChange={(e) => setChosen({ ...chosen, [key]: e.target.checked })}
                  />
                  <span>{c.label}</span>
                </label>
              );
            })}
          </fieldset>
          <div className="sg-dialog-actions">
            <button type="submit">Add to library</button>
            <button type="button" onClick={close}>
              Cancel
            </button>
          </div>
        </form>
      )}
    </Modal>
  );
}
