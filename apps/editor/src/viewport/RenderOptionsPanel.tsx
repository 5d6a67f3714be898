import {
  DEFAULT_RENDER_OPTIONS,
  RENDER_OPTION_TABLE,
  type OptionDescription,
  type OptionGroup,
} from '@sdfgraph/renderer';
import { checkParam, type ParamSpec, type ParamValue, type Vec3 } from '@sdfgraph/graph';
import { useEditor, useSlice } from '../useEditor';
import { ParamField } from '../shared/fields/ParamField';
import { effectiveOptions, isViewerOption } from './renderOptions';

const GROUP_TITLES: Record<OptionGroup, string> = {
  view: 'View',
  march: 'Ray march',
  lighting: 'Lighting',
  effects: 'Effects',
  lens: 'Lens',
  quality: 'Quality (recompiles)',
  renderer: 'Viewer (this browser)',
};

/** The option as a param spec, so the inspector's controls can edit it. */
function asSpec(d: OptionDescription): ParamSpec {
  switch (d.type) {
    case 'float':
    case 'int':
      return {
        name: d.key,
        type: d.type,
        default: d.default as number,
        min: d.min,
        max: d.max,
        step: d.step ?? (d.type === 'int' ? 1 : undefined),
        log: d.log,
        doc: d.doc,
      };
    case 'bool':
      return { name: d.key, type: 'bool', default: d.default as boolean, doc: d.doc };
    case 'enum':
      return { name: d.key, type: 'enum', options: d.options, default: d.default as string, doc: d.doc };
    case 'vec3':
      return { name: d.key, type: 'vec3', default: d.default as Vec3, doc: d.doc };
    case 'color':
      return { name: d.key, type: 'color', default: d.default as Vec3, doc: d.doc };
  }
}

/** Every renderer option, generated from the renderer's options table, grouped as the table groups them. */
export function RenderOptionsPanel() {
  const { docs, ui } = useEditor();
  const doc = useSlice(docs, (s) => s.doc);
  const viewer = useSlice(ui, (s) => s.viewer);
  const options = effectiveOptions(doc, viewer);
  const groups = [...new Set(RENDER_OPTION_TABLE.map((d) => d.group))];
  // The option's own range first (the field's entry takes any number), then the checks a file gets.
  const set = (d: OptionDescription, value: ParamValue): string | null => {
    const problem = checkParam(asSpec(d), value);
    if (problem) return `${d.label} ${problem}.`;
    if (!isViewerOption(d)) return docs.getState().setRenderOption(d.key, value);
    ui.getState().setViewerOption(d.key, value);
    return null;
  };
  return (
    <div className="sg-inspector sg-render-options">
      {groups.map((g) => (
        <section key={g} className="sg-section">
          <h3>{GROUP_TITLES[g]}</h3>
          {RENDER_OPTION_TABLE.filter((d) => d.group === g).map((d) => (
            <ParamField
              key={d.key}
              spec={asSpec(d)}
              label={d.label}
              value={options[d.key] as ParamValue}
              onChange={(v) => set(d, v)}
            />
          ))}
        </section>
      ))}
      <section className="sg-section">
        <button type="button" onClick={() => docs.getState().clearRenderOptions()} disabled={!doc.render}>
          Reset scene options
        </button>
        <p className="sg-muted">
          Defaults: {Object.keys(DEFAULT_RENDER_OPTIONS).length} options. Scene options are saved with the scene; viewer
          options stay in this browser.
        </p>
      </section>
    </div>
  );
}
