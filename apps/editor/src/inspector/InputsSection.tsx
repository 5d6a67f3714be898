import type { GraphNode, InputSpec } from '@sdfgraph/graph';
import { useEditor } from '../useEditor';
import { useScope } from '../shared/useScope';
import { connectionProblem } from '../shared/connection';
import { PORT_COLORS } from '../shared/portStyle';

/**
 * The shape inputs of the selected node, each with what drives it and a list of nodes that could:
 * the keyboard path for wiring, next to dragging on the canvas.
 */
export function InputsSection({ node, inputs }: { node: GraphNode; inputs: readonly InputSpec[] }) {
  const { docs, ui } = useEditor();
  const { graph: doc, catalog } = useScope();
  if (inputs.length === 0) return null;
  return (
    <section className="sg-section">
      <h3>Inputs</h3>
      {inputs.map((input) => {
        const edges = doc.edges.filter((e) => e.to.node === node.id && e.to.port === input.name);
        const candidates = doc.nodes.filter(
          (n) =>
            connectionProblem(doc, catalog, { node: n.id, port: 'out' }, { node: node.id, port: input.name }) ===
              null && !edges.some((e) => e.from.node === n.id),
        );
        return (
          <div className="sg-field" key={input.name}>
            <div className="sg-field-name">
              <span className="sg-dot" style={{ background: PORT_COLORS[input.type] }} />
              {input.name}
            </div>
            <div className="sg-field-control sg-input-list">
              {edges.map((e) => (
                <div className="sg-driven-field" key={e.from.node}>
                  <span>← {doc.nodes.find((n) => n.id === e.from.node)?.label || e.from.node}</span>
                  <button
                    type="button"
                    className="sg-small"
                    aria-label={`Disconnect ${e.from.node} from ${input.name}`}
                    onClick={() => docs.getState().disconnect(e)}
                  >
                    ✕
                  </button>
                </div>
              ))}
              {(input.variadic || edges.length === 0) && (
                <select
                  aria-label={`Connect to ${input.name}`}
                  value=""
                  onChange={(ev) => {
                    const reason = docs
                      .getState()
                      .connect({ node: ev.target.value, port: 'out' }, { node: node.id, port: input.name });
                    if (reason) ui.getState().toast(reason, 'error');
                  }}
                >
                  <option value="">{candidates.length ? `connect ${input.type}…` : 'no compatible node'}</option>
                  {candidates.map((n) => (
                    <option key={n.id} value={n.id}>
                      {n.label ? `${n.label} (${n.id})` : n.id}
                    </option>
                  ))}
                </select>
              )}
            </div>
          </div>
        );
      })}
    </section>
  );
}
