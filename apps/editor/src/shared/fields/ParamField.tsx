import type { ParamSpec, ParamValue, Vec3 } from '@sdfgraph/graph';
import { NumberField } from './NumberField';
import { Vec3Field } from './Vec3Field';
import { ColorField } from './ColorField';

interface Props {
  spec: ParamSpec;
  value: ParamValue;
  /** Label of the node driving this param through an edge, if any. */
  driver?: string;
  /** Shown instead of the param name (group instances). */
  label?: string;
  onChange(value: ParamValue): string | null;
  onDisconnect?(): void;
}

/** One param row, its control chosen from the catalog spec. */
export function ParamField({ spec, value, driver, label, onChange, onDisconnect }: Props) {
  const name = label ?? spec.name;
  let control;
  if (driver) {
    control = (
      <div className="sg-driven-field">
        <span title={`${name} is driven by ${driver}`}>connected ← {driver}</span>
        {onDisconnect && (
          <button type="button" className="sg-small" onClick={onDisconnect} aria-label={`Disconnect ${name}`}>
            ✕
          </button>
        )}
      </div>
    );
  } else {
    switch (spec.type) {
      case 'float':
      case 'int':
        control = (
          <NumberField
            name={name}
            value={value as number}
            min={spec.min}
            max={spec.max}
            step={spec.step}
            integer={spec.type === 'int'}
            log={spec.log}
            onChange={onChange}
          />
        );
        break;
      case 'vec3':
        control = (
          <Vec3Field
            name={name}
            value={value as Vec3}
            min={spec.min}
            max={spec.max}
            step={spec.step}
            onChange={onChange}
          />
        );
        break;
      case 'color':
        control = <ColorField name={name} value={value as Vec3} onChange={onChange} />;
        break;
      case 'bool':
        control = (
          <label className="sg-toggle">
            <input
              type="checkbox"
              aria-label={name}
              checked={value as boolean}
              onChange={(e) => onChange(e.target.checked)}
            />
            <span>{value ? 'on' : 'off'}</span>
          </label>
        );
        break;
      case 'enum':
        control = (
          <select aria-label={name} value={value as string} onChange={(e) => onChange(e.target.value)}>
            {spec.options.map((o) => (
              <option key={o} value={o}>
                {o}
              </option>
            ))}
          </select>
        );
        break;
    }
  }
  return (
    <div className={`sg-field${driver ? ' is-driven' : ''}`}>
      <div className="sg-field-name" title={spec.doc ?? spec.name}>
        {name}
      </div>
      <div className="sg-field-control">{control}</div>
    </div>
  );
}
