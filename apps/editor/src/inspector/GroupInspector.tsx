import { CATALOG } from '@sdfgraph/compiler';
import type { GraphNode } from '@sdfgraph/graph';
import { useEditor, useSlice } from '../useEditor';
import { ParamField } from '../shared/fields/ParamField';
import { useScope } from '../shared/useScope';

/**
 * A multi-selection. When it is exactly one inserted group, the group's exposed params are edited
 * here; otherwise the selected nodes are listed.
 */
export function GroupInspector({ nodes }: { nodes: GraphNode[] }) {
  const { docs, library, ui } = useEditor();
  const { catalog } = useScope();
  const instances = useSlice(library.state, (s) => s.instances);
  const ids = new Set(nodes.map((n) => n.id));
  const instance = [...instances]
    .reverse()
    .find((i) => i.nodes.length === ids.size && i.nodes.every((id) => ids.has(id)));
  return (
    <div className="sg-inspector">
      {instance && (
        <section className="sg-section">
          <h3>
            {instance.name} <span className="sg-muted">group</span>
          </h3>
          {instance.exposed.length === 0 && <p className="sg-muted">This group exposes no params.</p>}
          {instance.exposed.map((e) => {
            const node = nodes.find((n) => n.id === e.node);
            const spec = node && CATALOG.get(node.kind)?.params.find((p) => p.name === e.param);
            if (!node || !spec) return null;
            return (
              <ParamField
                key={`${e.node}.${e.param}`}
                spec={spec}
                label={e.label}
                value={node.params[e.param]}
                onChange={(v) => docs.getState().setParam(node.id, e.param, v)}
              />
            );
          })}
        </section>
      )}
      <section className="sg-section">
        <h3>{nodes.length} nodes selected</h3>
        <ul className="sg-node-list">
          {nodes.map((n) => (
            <li key={n.id}>
              <button type="button" className="sg-link" onClick={() => docs.getState().select([n.id])}>
                {n.label || n.id}
              </button>{' '}
              <span className="sg-muted">{catalog.get(n.kind)?.title}</span>
            </li>
          ))}
        </ul>
        <button type="button" onClick={() => ui.getState().openDialog('group')}>
          Make definition
        </button>
      </section>
    </div>
  );
}
