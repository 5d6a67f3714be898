import { definitionIdOf, type GlslDefinition, type GraphNode, type Vec3 } from '@sdfgraph/graph';
import { useEditor, useSlice } from '../useEditor';
import { findDefinition } from '../store/scope';
import { NumberField } from '../shared/fields/NumberField';
import { Vec3Field } from '../shared/fields/Vec3Field';
import { ParamDeclaration, ShapeInputsSection, useApply } from './DefinitionInspector';
import { freshParamName, setDefinitionParams } from '../store/definitionEdits';
import { GlslCodeField } from './GlslCodeField';
import { setGlslBound, setGlslCode, setGlslLipschitz } from '../store/glslEdits';

/**
 * The inspector of a custom GLSL node's definition (shown with any of its instances): the code, its params
 * and shape inputs (the body sees params as variables and calls shape inputs as functions), the declared
 * Lipschitz bound and an optional bounding sphere. Every edit goes through the graph ops, so every instance
 * follows and undo works.
 */
export function GlslSection({ def }: { def: GlslDefinition }) {
  const apply = useApply();
  const bound = def.glsl.bound;
  const names = [...def.params.map((p) => p.name), ...def.shapes];
  return (
    <>
      <section className="sg-section" aria-label="GLSL code">
        <h3>
          GLSL <span className="sg-muted">float f(vec3 p)</span>
        </h3>
        <GlslCodeField def={def} onCommit={(code) => apply((d) => setGlslCode(d, def.id, code))} />
      </section>
      <section className="sg-section" aria-label="GLSL params">
        <h3>Declared params</h3>
        <p className="sg-muted">Every instance sets these; the code reads each by its name (a colour is a vec3).</p>
        <div className="sg-def-params">
          {def.params.map((p) => (
            <ParamDeclaration key={p.name} def={def} param={p} />
          ))}
        </div>
        <button
          type="button"
          onClick={() =>
            apply((d) =>
              setDefinitionParams(d, def.id, [
                ...def.params,
                { name: freshParamName(names), type: 'float', default: 0.5, min: 0, max: 1 },
              ]),
            )
          }
        >
          Add param
        </button>
      </section>
      <ShapeInputsSection
        def={def}
        label="GLSL shape inputs"
        note="Each is a wire into the node; the code calls it as float name(vec3 q)."
      />
      <section className="sg-section" aria-label="GLSL bounds">
        <h3>Marching</h3>
        <div className="sg-field">
          <span className="sg-field-name" title="Upper bound of |grad f|: the march divides its step by it">
            Lipschitz
          </span>
          <div className="sg-field-control">
            <NumberField
              name="Lipschitz"
              value={def.glsl.lipschitz ?? 1}
              min={0.01}
              max={1000}
              step={0.1}
              log
              onChange={(v) => apply((d) => setGlslLipschitz(d, def.id, v))}
            />
          </div>
        </div>
        <label className="sg-field">
          <span className="sg-field-name">bounded</span>
          <input
            type="checkbox"
            aria-label="bounding sphere"
            checked={!!bound}
            onChange={(e) =>
              apply((d) => setGlslBound(d, def.id, e.target.checked ? { center: [0, 0, 0], radius: 1 } : null))
            }
          />
        </label>
        {bound && (
          <>
            <div className="sg-field">
              <span className="sg-field-name">centre</span>
              <div className="sg-field-control">
                <Vec3Field
                  name="bound centre"
                  value={bound.center}
                  onChange={(v: Vec3) => apply((d) => setGlslBound(d, def.id, { ...bound, center: v }))}
                />
              </div>
            </div>
            <div className="sg-field">
              <span className="sg-field-name">radius</span>
              <div className="sg-field-control">
                <NumberField
                  name="bound radius"
                  value={bound.radius}
                  min={0.001}
                  max={1000}
                  step={0.01}
                  onChange={(v) => apply((d) => setGlslBound(d, def.id, { ...bound, radius: v }))}
                />
              </div>
            </div>
            <p className="sg-muted">Nothing of the shape may reach outside this sphere: it is skipped beyond it.</p>
          </>
        )}
      </section>
    </>
  );
}

/** The GLSL sections of a node's inspector when the node is an instance of a GLSL definition; nothing otherwise. */
export function GlslInstanceSection({ node }: { node: GraphNode }) {
  const { docs } = useEditor();
  const doc = useSlice(docs, (s) => s.doc);
  const id = definitionIdOf(node.kind);
  const def = id ? findDefinition(doc, id) : undefined;
  return def?.glsl ? <GlslSection def={def as GlslDefinition} /> : null;
}
