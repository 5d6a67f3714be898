import { MAX_LIGHTS, newLight, type Light, type ParamSpec, type ParamValue, type Vec3 } from '@sdfgraph/graph';
import { sceneLights } from '@sdfgraph/renderer';
import { useEditor, useSlice } from '../useEditor';
import { ParamField } from '../shared/fields/ParamField';
import { effectiveOptions } from '../viewport/renderOptions';

/** The fields of a light as param specs, so the inspector's controls edit them (ranges as lights.ts checks them). */
const FIELDS: Record<string, ParamSpec> = {
  type: {
    name: 'type',
    type: 'enum',
    options: ['directional', 'point'],
    default: 'directional',
    doc: 'Directional: from far away along a direction; point: from a position, falling off with distance.',
  },
  direction: { name: 'direction', type: 'vec3', default: [0.5, 0.8, 0.33], doc: 'Direction towards the light.' },
  position: {
    name: 'position',
    type: 'vec3',
    default: [2, 3, 2],
    doc: 'Where the light is (drag its handle in the 3D view).',
  },
  color: { name: 'color', type: 'color', default: [1, 1, 1], doc: 'Colour of the light.' },
  intensity: {
    name: 'intensity',
    type: 'float',
    default: 1,
    min: 0,
    max: 100,
    step: 0.1,
    log: true,
    doc: 'Brightness; a point light falls off with the square of the distance.',
  },
  shadows: {
    name: 'shadows',
    type: 'bool',
    default: true,
    doc: 'This light casts a soft shadow (with the Soft shadows render option on).',
  },
  softness: {
    name: 'softness',
    type: 'float',
    default: 16,
    min: 1,
    max: 256,
    log: true,
    doc: "Shadow sharpness k (Quilez's soft shadows): large is hard, small is a wide penumbra.",
  },
};

/** `light` with field `key` set to `value`; a new type keeps colour, intensity and shadow. */
function withField(light: Light, key: string, value: ParamValue): Light {
  if (key === 'type') {
    if (value === light.type) return light;
    const { type: _t, ...rest } = light as Light & { direction?: Vec3; position?: Vec3 };
    const shared = { color: rest.color, intensity: rest.intensity, shadows: rest.shadows, softness: rest.softness };
    return value === 'point'
      ? { type: 'point', position: [2, 3, 2], ...shared }
      : { type: 'directional', direction: [0.5, 0.8, 0.33], ...shared };
  }
  return { ...light, [key]: value } as Light;
}

/** The scene's lights: add (up to four), remove, and edit each one's type, colour, intensity, place and shadow. */
export function LightsPanel() {
  const { docs, ui } = useEditor();
  const doc = useSlice(docs, (s) => s.doc);
  const viewer = useSlice(ui, (s) => s.viewer);
  const own = doc.lights ?? [];
  const set = (lights: Light[]) => docs.getState().setLights(lights);
  const add = () => {
    // The first light added keeps the render options' light beside it, so the scene's look stays.
    const base = own.length > 0 ? own : [...sceneLights(effectiveOptions(doc, viewer), undefined)];
    set([...base, newLight('point', base.length)]);
  };
  return (
    <div className="sg-inspector sg-lights" aria-label="Lights">
      {own.length === 0 && (
        <p className="sg-muted">
          This scene is lit by the single light of its Render options (Light direction, Light colour). Add a light to
          give it up to {MAX_LIGHTS} lights of its own.
        </p>
      )}
      {own.map((light, i) => (
        <section key={i} className="sg-section" aria-label={`Light ${i + 1}`}>
          <h3>
            Light {i + 1}
            <button
              type="button"
              className="sg-small"
              aria-label={`Remove light ${i + 1}`}
              onClick={() => set(own.filter((_, j) => j !== i))}
            >
              Remove
            </button>
          </h3>
          {(
            [
              'type',
              light.type === 'point' ? 'position' : 'direction',
              'color',
              'intensity',
              'shadows',
              'softness',
            ] as const
          ).map((key) => (
            <ParamField
              key={key}
              spec={FIELDS[key]}
              label={`Light ${i + 1} ${key}`}
              value={(light as unknown as Record<string, ParamValue>)[key]}
              onChange={(v) => set(own.map((l, j) => (j === i ? withField(l, key, v) : l)))}
            />
          ))}
        </section>
      ))}
      <section className="sg-section">
        <button type="button" onClick={add} disabled={own.length >= MAX_LIGHTS}>
          Add light
        </button>
        {own.length >= MAX_LIGHTS && <p className="sg-muted">A scene holds at most {MAX_LIGHTS} lights.</p>}
      </section>
    </div>
  );
}
