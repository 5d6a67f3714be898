import { getKind } from '@sdfgraph/compiler';
import { LIMITS, type GraphNode } from '@sdfgraph/graph';
import { useScope } from '../shared/useScope';
import { DefinitionInspector, InstanceSection } from './DefinitionInspector';
import { problemsIn } from '../store/scope';
import { useEditor, useSlice } from '../useEditor';
import { AnimatedParamField } from './AnimatedParamField';
import { InputsSection } from './InputsSection';
import { GlslInstanceSection } from './GlslSection';
import { GroupInspector } from './GroupInspector';
import { useProblems } from '../shared/useProblems';
import { useTextGesture } from '../shared/fields/useGesture';

/** Edits the selected node: label, params (controls generated from the catalog) and inputs. */
export function Inspector() {
  const { docs } = useEditor();
  const { graph: doc, path } = useScope();
  const selection = useSlice(docs, (s) => s.selection);
  const nodes = selection.map((id) => doc.nodes.find((n) => n.id === id)).filter((n): n is GraphNode => !!n);
  if (nodes.length === 0) return path.length > 0 ? <DefinitionInspector /> : <SceneInspector />;
  if (nodes.length > 1) return <GroupInspector nodes={nodes} />;
  return <NodeInspector node={nodes[0]} />;
}

function SceneInspector() {
  const { docs } = useEditor();
  // Typing a name is one undo step, not one per key.
  const typing = useTextGesture();
  const doc = useSlice(docs, (s) => s.doc);
  return (
    <div className="sg-inspector">
      <section className="sg-section">
        <h3>Scene</h3>
        <div className="sg-field">
          <label className="sg-field-name" htmlFor="sg-scene-name">
            name
          </label>
          <div className="sg-field-control">
            <input
              id="sg-scene-name"
              type="text"
              value={doc.name ?? ''}
              maxLength={LIMITS.nameLength}
              onFocus={typing.start}
              onBlur={typing.end}
              onChange={(e) => docs.getState().setName(e.target.value)}
            />
          </div>
        </div>
        <p className="sg-muted">
          {doc.nodes.length} nodes · {doc.edges.length} connections
        </p>
        <p className="sg-muted">
          Select a node to edit it. Add nodes from the palette by clicking or dragging them onto the canvas.
        </p>
      </section>
    </div>
  );
}

function NodeInspector({ node }: { node: GraphNode }) {
  const { docs } = useEditor();
  const typing = useTextGesture();
  const { graph: doc, catalog } = useScope();
  const root = useSlice(docs, (s) => s.doc);
  const path = useSlice(docs, (s) => s.path);
  const problems = problemsIn(useProblems(), root, path).filter((p) => p.nodeId === node.id);
  const sig = catalog.get(node.kind);
  const kind = getKind(node.kind);
  if (!sig) return null;
  const driverOf = (param: string) => {
    const e = doc.edges.find((x) => x.to.node === node.id && x.to.port === param);
    return e ? { edge: e, label: doc.nodes.find((n) => n.id === e.from.node)?.label || e.from.node } : undefined;
  };
  return (
    <div className="sg-inspector">
      <section className="sg-section">
        <h3>
          {sig.title} <span className="sg-muted">{node.id}</span>
        </h3>
        {kind?.doc && <p className="sg-doc">{kind.doc}</p>}
        {problems.map((p, i) => (
          <p key={i} className="sg-problem-line" role="alert">
            ⚠ {p.message}
          </p>
        ))}
        <div className="sg-field">
          <label className="sg-field-name" htmlFor="sg-node-label">
            label
          </label>
          <div className="sg-field-control">
            <input
              id="sg-node-label"
              type="text"
              value={node.label ?? ''}
              placeholder={node.id}
              maxLength={LIMITS.labelLength}
              onFocus={typing.start}
              onBlur={typing.end}
              onChange={(e) => docs.getState().setLabel(node.id, e.target.value)}
            />
          </div>
        </div>
      </section>
      {sig.params.length > 0 && (
        <section className="sg-section">
          <h3>Params</h3>
          {sig.params.map((spec) => {
            const d = driverOf(spec.name);
            return (
              <AnimatedParamField
                key={spec.name}
                nodeId={node.id}
                spec={spec}
                value={node.params[spec.name]}
                driver={d?.label}
                onChange={(v) => docs.getState().setParam(node.id, spec.name, v)}
                onDisconnect={d ? () => docs.getState().disconnect(d.edge) : undefined}
              />
            );
          })}
        </section>
      )}
      <InstanceSection node={node} />
      <GlslInstanceSection node={node} />
      <InputsSection node={node} inputs={sig.inputs} />
      {sig.output === null && doc.edges.every((e) => e.to.node !== node.id) && (
        <p className="sg-muted sg-pad">Connect a shape to this node's input to render it.</p>
      )}
    </div>
  );
}
