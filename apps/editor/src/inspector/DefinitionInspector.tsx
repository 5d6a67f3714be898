import { useState } from 'react';
import {
  definitionIdOf,
  definitionParamSpec,
  isGraphDefinition,
  LIMITS,
  PARAM_KIND,
  SHAPE_KIND,
  type Definition,
  type DefinitionParam,
  type GraphNode,
  type OpResult,
  type SceneDocument,
} from '@sdfgraph/graph';
import { useEditor, useSlice } from '../useEditor';
import { ParamField } from '../shared/fields/ParamField';
import { useTextGesture } from '../shared/fields/useGesture';
import { findDefinition, openDefinitionOf } from '../store/scope';
import {
  definitionUses,
  freshParamName,
  setDefinitionName,
  setDefinitionParams,
  setDefinitionShapes,
} from '../store/definitionEdits';
import { inlineSelectedInstance, exportDefinitionFile } from '../definitionActions';

/** The param-name rule of the format (params and shape inputs). */
const NAME_RULE = /^[a-z][A-Za-z0-9]*$/;

function nameProblem(name: string, taken: readonly string[]): string | null {
  if (!NAME_RULE.test(name)) return `“${name}” is not a valid name: a lower-case letter, then letters and digits.`;
  if (taken.includes(name)) return `“${name}” is already taken in this definition.`;
  return null;
}

/** Applies a document edit (a pure op on the whole document) through the store, toasting the refusal reason. */
/** Applies a pure document edit through the store; the refusal, if any, becomes a toast. */
export function useApply() {
  const { docs, ui } = useEditor();
  return (make: (doc: SceneDocument) => SceneDocument | OpResult) => {
    const r = make(docs.getState().doc);
    const reason =
      'ok' in r ? (r.ok ? docs.getState().applyDocument(r.doc) : r.reason) : docs.getState().applyDocument(r);
    if (reason) ui.getState().toast(reason, 'error');
    return reason;
  };
}

/** A name field that commits on Enter or blur (a half-typed name is never applied), with its problem. */
export function NameField({
  label,
  value,
  taken,
  onCommit,
}: {
  label: string;
  value: string;
  taken: string[];
  onCommit(v: string): void;
}) {
  const [text, setText] = useState(value);
  const [shown, setShown] = useState(value);
  if (shown !== value) {
    setShown(value);
    setText(value);
  }
  const problem = text === value ? null : nameProblem(text, taken);
  const commit = () => {
    if (text !== value && !problem) onCommit(text);
    else setText(value);
  };
  return (
    <>
      <input
        type="text"
        aria-label={label}
        value={text}
        maxLength={LIMITS.labelLength}
        onChange={(e) => setText(e.target.value)}
        onBlur={commit}
        onKeyDown={(e) => e.key === 'Enter' && commit()}
      />
      {problem && <p className="sg-error-text">{problem}</p>}
    </>
  );
}

/** One exposed param's declaration: name, type, default and range. */
export function ParamDeclaration({ def, param }: { def: Definition; param: DefinitionParam }) {
  const apply = useApply();
  const others = def.params.filter((p) => p !== param);
  const replace = (next: DefinitionParam, renamed: Record<string, string> = {}) =>
    apply((doc) =>
      setDefinitionParams(
        doc,
        def.id,
        def.params.map((p) => (p === param ? next : p)),
        renamed,
      ),
    );
  const retype = (type: DefinitionParam['type']) =>
    replace(
      type === 'float'
        ? { name: param.name, type, default: 0, min: 0, max: 1 }
        : { name: param.name, type, default: [0.5, 0.5, 0.5] },
    );
  const range = (key: 'min' | 'max', v: string) => {
    if (param.type === 'color') return;
    const n = v.trim() === '' ? undefined : Number(v);
    if (n !== undefined && !Number.isFinite(n)) return;
    const next = { ...param, [key]: n } as DefinitionParam;
    if (n === undefined) delete (next as { min?: number; max?: number })[key];
    replace(next);
  };
  return (
    <div className="sg-def-param" data-testid={`def-param-${param.name}`}>
      <div className="sg-def-param-head">
        <NameField
          label={`param ${param.name} name`}
          value={param.name}
          taken={others.map((p) => p.name)}
          onCommit={(name) => replace({ ...param, name }, { [param.name]: name })}
        />
        <select
          aria-label={`param ${param.name} type`}
          value={param.type}
          onChange={(e) => retype(e.target.value as DefinitionParam['type'])}
        >
          <option value="float">float</option>
          <option value="vec3">vec3</option>
          <option value="color">colour</option>
        </select>
        <button
          type="button"
          className="sg-small"
          aria-label={`Remove param ${param.name}`}
          onClick={() => apply((doc) => setDefinitionParams(doc, def.id, others))}
        >
          ✕
        </button>
      </div>
      <ParamField
        spec={definitionParamSpec(param)}
        label={`${param.name} default`}
        value={param.default}
        onChange={(v) => replace({ ...param, default: v } as DefinitionParam)}
      />
      {param.type !== 'color' && (
        <div className="sg-def-param-head">
          <span className="sg-muted">range</span>
          {(['min', 'max'] as const).map((key) => (
            <input
              // Keyed by the value, so that undo or another tab's change shows (the field is uncontrolled).
              key={`${key}:${param[key] ?? ''}`}
              type="number"
              aria-label={`param ${param.name} ${key}`}
              placeholder={key}
              defaultValue={param[key] ?? ''}
              onBlur={(e) => range(key, e.target.value)}
            />
          ))}
        </div>
      )}
    </div>
  );
}

/** Shown while a definition is open and nothing is selected: the definition's name, params and shape inputs. */
export function DefinitionInspector() {
  const { docs } = useEditor();
  const doc = useSlice(docs, (s) => s.doc);
  const path = useSlice(docs, (s) => s.path);
  const typing = useTextGesture();
  const apply = useApply();
  const def = openDefinitionOf(doc, path);
  if (!def) return null;
  const uses = definitionUses(doc, def.id);
  const addParam = () =>
    apply((d) =>
      setDefinitionParams(d, def.id, [
        ...def.params,
        { name: freshParamName(def.params.map((p) => p.name)), type: 'float', default: 0.5, min: 0, max: 1 },
      ]),
    );
  return (
    <div className="sg-inspector">
      <section className="sg-section">
        <h3>
          Definition <span className="sg-muted">{def.id}</span>
        </h3>
        <div className="sg-field">
          <label className="sg-field-name" htmlFor="sg-def-name">
            name
          </label>
          <div className="sg-field-control">
            <input
              id="sg-def-name"
              type="text"
              value={def.name}
              maxLength={200}
              onFocus={typing.start}
              onBlur={typing.end}
              onChange={(e) => apply((d) => setDefinitionName(d, def.id, e.target.value))}
            />
          </div>
        </div>
        <p className="sg-muted">
          Used by {uses.scene.length} instance{uses.scene.length === 1 ? '' : 's'} in the scene
          {uses.definitions.length > 0 ? ` and inside ${uses.definitions.join(', ')}` : ''}. Every instance follows an
          edit here.
        </p>
        <button type="button" onClick={() => exportDefinitionFile(doc, def.id)}>
          Export definition…
        </button>
      </section>
      <section className="sg-section">
        <h3>Params</h3>
        <p className="sg-muted">Each instance sets these; a Param node inside reads one.</p>
        <div className="sg-def-params">
          {def.params.map((p) => (
            <ParamDeclaration key={p.name} def={def} param={p} />
          ))}
        </div>
        <button type="button" onClick={addParam} disabled={!isGraphDefinition(def)}>
          Add param
        </button>
      </section>
      <ShapeInputsSection def={def} />
    </div>
  );
}

/**
 * The shape inputs of a definition (graph or GLSL): rename, remove, add. Names are unique among the
 * definition's params and shapes, since both become ports of every instance.
 */
export function ShapeInputsSection({ def, note, label }: { def: Definition; note?: string; label?: string }) {
  const apply = useApply();
  const names = [...def.params.map((p) => p.name), ...def.shapes];
  return (
    <section className="sg-section" aria-label={label}>
      <h3>Shape inputs</h3>
      {note && <p className="sg-muted">{note}</p>}
      {def.shapes.map((name) => (
        <div className="sg-def-param-head" key={name}>
          <NameField
            label={`shape ${name} name`}
            value={name}
            taken={names.filter((n) => n !== name)}
            onCommit={(next) =>
              apply((d) =>
                setDefinitionShapes(
                  d,
                  def.id,
                  def.shapes.map((s) => (s === name ? next : s)),
                  { [name]: next },
                ),
              )
            }
          />
          <button
            type="button"
            className="sg-small"
            aria-label={`Remove shape input ${name}`}
            onClick={() =>
              apply((d) =>
                setDefinitionShapes(
                  d,
                  def.id,
                  def.shapes.filter((s) => s !== name),
                ),
              )
            }
          >
            ✕
          </button>
        </div>
      ))}
      <button
        type="button"
        onClick={() => apply((d) => setDefinitionShapes(d, def.id, [...def.shapes, freshParamName(names, 'shape')]))}
      >
        Add shape input
      </button>
    </section>
  );
}

/**
 * Extra rows of a single node's inspector for the kinds definitions bring: an instance gets "Open
 * definition" and "Inline"; a Param node inside a definition shows the declaration of the param it reads.
 */
export function InstanceSection({ node }: { node: GraphNode }) {
  const editor = useEditor();
  const doc = useSlice(editor.docs, (s) => s.doc);
  const path = useSlice(editor.docs, (s) => s.path);
  const id = definitionIdOf(node.kind);
  if (id) {
    const def = findDefinition(doc, id);
    return (
      <section className="sg-section">
        <h3>
          Definition <span className="sg-muted">{def?.name ?? id}</span>
        </h3>
        <div className="sg-def-param-head">
          {def && isGraphDefinition(def) && (
            <button
              type="button"
              onClick={() => editor.docs.getState().openDefinition(id)}
              title="Or double-click the node"
            >
              Open definition
            </button>
          )}
          {def && isGraphDefinition(def) && (
            <button
              type="button"
              onClick={() => inlineSelectedInstance(editor, node.id)}
              title="Replace this instance by the nodes it stands for"
            >
              Inline
            </button>
          )}
        </div>
      </section>
    );
  }
  const open = openDefinitionOf(doc, path);
  if (node.kind === PARAM_KIND && open) {
    const param = open.params.find((p) => p.name === node.params.name);
    return param ? (
      <section className="sg-section">
        <h3>Param declaration</h3>
        <ParamDeclaration def={open} param={param} />
      </section>
    ) : null;
  }
  if (node.kind === SHAPE_KIND && open)
    return (
      <section className="sg-section">
        <p className="sg-muted">
          Shape input “{String(node.params.name)}”: each instance’s “{String(node.params.name)}” wire arrives here.
        </p>
      </section>
    );
  return null;
}
