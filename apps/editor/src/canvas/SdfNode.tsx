import { memo } from 'react';
import { Handle, Position, type NodeProps } from '@xyflow/react';
import { definitionIdOf, nodeOutputType, paramPortType, type ParamSpec, type PortType } from '@sdfgraph/graph';
import type { SdfFlowNode } from './flowModel';
import { formatParam } from '../shared/format';
import { linearToHex } from '../shared/color';
import { useEditor, useSlice } from '../useEditor';
import { animatedParams, hasNodeTracks } from './animatedParams';
import { CATEGORY_COLORS, PORT_COLORS, PORT_TAGS } from '../shared/portStyle';

interface Row {
  name: string;
  type: PortType | null;
  spec?: ParamSpec;
}

function PortHandle({ name, type, kind }: { name: string; type: PortType; kind: 'source' | 'target' }) {
  return (
    <Handle
      type={kind}
      id={name}
      position={kind === 'target' ? Position.Left : Position.Right}
      className="sg-handle"
      style={{ background: PORT_COLORS[type] }}
      title={`${name}: ${type}`}
    />
  );
}

/** A node on the canvas: title, one row per port or param with its value, output on the right. */
function SdfNodeView({ data, selected }: NodeProps<SdfFlowNode>) {
  const { node, sig, drivers, problems, isOutput } = data;
  const rows: Row[] = [
    ...sig.inputs.map((p) => ({ name: p.name, type: p.type })),
    ...sig.params.map((spec) => ({ name: spec.name, type: paramPortType(spec), spec })),
  ];
  const accent = CATEGORY_COLORS[sig.category] ?? '#666';
  const title = node.label ? node.label : sig.title;
  // def.param nodes output the type of the param they name.
  const output = nodeOutputType(sig, node.params);
  const instance = definitionIdOf(node.kind) !== null;
  const editor = useEditor();
  const animation = useSlice(editor.docs, (s) => s.doc.animation);
  // Tracks target the scene's own nodes (as in the inspector); only keyed cards re-render as the playhead moves.
  const keyed = useSlice(editor.docs, (s) => s.path.length === 0) && hasNodeTracks(animation, node.id);
  const time = useSlice(editor.playback, (s) => (keyed ? s.time : 0));
  const params = keyed ? animatedParams(animation, node.id, node.params, time) : node.params;
  return (
    <div
      className={`sg-node${selected ? ' is-selected' : ''}${problems.length ? ' has-problem' : ''}${isOutput ? ' is-output' : ''}`}
      data-testid={`node-${node.id}`}
      aria-label={`${sig.title} node ${node.id}`}
      title={instance ? 'Double-click to open the definition' : undefined}
    >
      <div className="sg-node-head" style={{ borderTopColor: accent }}>
        <span className="sg-node-title" title={node.label ? `${node.label} (${sig.title})` : sig.title}>
          {title}
        </span>
        <span className="sg-node-id">{node.label ? sig.title : node.id}</span>
        {output && (
          <span className="sg-port-out">
            <span className="sg-port-tag">{PORT_TAGS[output]}</span>
            <PortHandle name="out" type={output} kind="source" />
          </span>
        )}
      </div>
      {problems.length > 0 && (
        <div className="sg-node-problem" title={problems.join('\n')} role="alert">
          ⚠ {problems[0]}
        </div>
      )}
      <div className="sg-node-body">
        {rows.map((r) => {
          const driver = drivers[r.name];
          const value = r.spec ? params[r.spec.name] : undefined;
          return (
            <div key={r.name} className={`sg-row${r.type ? ' is-port' : ''}${driver ? ' is-driven' : ''}`}>
              {r.type && <PortHandle name={r.name} type={r.type} kind="target" />}
              <span className="sg-row-name">{r.name}</span>
              {r.type && <span className="sg-port-tag">{PORT_TAGS[r.type]}</span>}
              <span className="sg-row-value">
                {driver ? (
                  <span className="sg-driven" title={`Driven by ${driver}`}>
                    ← {driver}
                  </span>
                ) : r.spec && value !== undefined ? (
                  r.spec.type === 'color' && Array.isArray(value) ? (
                    <span className="sg-swatch" style={{ background: linearToHex(value) }} />
                  ) : (
                    formatParam(r.spec, value)
                  )
                ) : r.type === 'sdf' ? (
                  <span className="sg-empty">{sig.inputs.find((i) => i.name === r.name)?.variadic ? 'many' : '—'}</span>
                ) : null}
              </span>
            </div>
          );
        })}
      </div>
    </div>
  );
}

export const SdfNode = memo(SdfNodeView);
