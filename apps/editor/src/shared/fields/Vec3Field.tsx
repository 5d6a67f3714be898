import { useEffect, useState } from 'react';
import type { Vec3 } from '@sdfgraph/graph';
import { formatNumber } from '../format';

interface Props {
  name: string;
  value: Vec3;
  min?: number;
  max?: number;
  step?: number;
  disabled?: boolean;
  onChange(value: Vec3): string | null;
}

const AXES = ['x', 'y', 'z'] as const;

/** Three typed number entries; each commit (Enter, blur, spinner) is one undo step. */
export function Vec3Field({ name, value, min, max, step, disabled, onChange }: Props) {
  const [texts, setTexts] = useState(value.map(formatNumber));
  const [error, setError] = useState<string | null>(null);
  useEffect(() => setTexts(value.map(formatNumber)), [value]);

  const commit = (i: number, text: string) => {
    const n = Number(text);
    if (text.trim() === '' || !Number.isFinite(n)) {
      setError('Enter a number.');
      return;
    }
    if (n === value[i]) return setError(null);
    const next = [...value] as Vec3;
    next[i] = n;
    setError(onChange(next));
  };
  return (
    <div className="sg-vec3" role="group" aria-label={name}>
      {AXES.map((axis, i) => (
        <label key={axis} className="sg-vec3-axis">
          <span aria-hidden="true">{axis}</span>
          <input
            type="number"
            aria-label={`${name} ${axis}`}
            className={error ? 'is-invalid' : undefined}
            value={texts[i]}
            min={min}
            max={max}
            step={step ?? 0.01}
            disabled={disabled}
            onChange={(e) => {
              const t = [...texts];
              t[i] = e.target.value;
              setTexts(t);
              // Spinner clicks and arrow keys commit at once; typed text waits for Enter or blur.
              const native = e.nativeEvent as InputEvent;
              if (!native.inputType) commit(i, e.target.value);
            }}
            onBlur={(e) => commit(i, e.target.value)}
            onKeyDown={(e) => e.key === 'Enter' && commit(i, (e.target as HTMLInputElement).value)}
          />
        </label>
      ))}
      {error && (
        <div className="sg-field-error" role="alert">
          {error}
        </div>
      )}
    </div>
  );
}
