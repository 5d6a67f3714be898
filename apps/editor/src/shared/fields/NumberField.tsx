import { useEffect, useState, type KeyboardEvent } from 'react';
import { formatNumber } from '../format';
import { useGesture } from './useGesture';
import { fromPosition, sliderScaleFor, SLIDER_STEPS, toPosition } from './sliderScale';

interface Props {
  name: string;
  value: number;
  min: number;
  max: number;
  step?: number;
  integer?: boolean;
  /** The catalog's or option table's slider suggestion (see sliderScaleFor). */
  log?: boolean;
  disabled?: boolean;
  /** Returns null when accepted, or why the value was refused. */
  onChange(value: number): string | null;
}

/** A slider over the catalog's range (logarithmic where it spans decades) plus a typed entry; a slider drag is one undo step. */
export function NumberField({ name, value, min, max, step, integer, log, disabled, onChange }: Props) {
  const gesture = useGesture();
  const scale = sliderScaleFor({ min, max, step, integer, log });
  const [text, setText] = useState(formatNumber(value));
  const [error, setError] = useState<string | null>(null);
  // While the entry has focus its text is the user's: a refused value stays there to be fixed.
  const [editing, setEditing] = useState(false);
  useEffect(() => {
    if (!editing) setText(formatNumber(value));
  }, [value, editing]);

  const commit = () => {
    const n = Number(text.trim());
    if (text.trim() === '' || !Number.isFinite(n)) {
      setError('Enter a number.');
      return;
    }
    const v = integer ? Math.round(n) : n;
    if (v === value) {
      setError(null);
      setText(formatNumber(value));
      return;
    }
    const problem = onChange(v);
    setError(problem);
    if (!problem) setText(formatNumber(v));
  };
  const onKey = (e: KeyboardEvent<HTMLInputElement>) => {
    if (e.key === 'Enter') commit();
    if (e.key === 'Escape') {
      setText(formatNumber(value));
      setError(null);
    }
  };
  // The input's own snapping counts steps from `min` (0.001 + k * 0.01 = 2.501); snap to multiples
  // of the catalog step instead, so a drag lands on the values the catalog means.
  const snap = (v: number) => {
    const s = step ?? (integer ? 1 : 0);
    const snapped = s > 0 ? Number((Math.round(v / s) * s).toFixed(decimalsOf(s))) : v;
    return Math.min(max, Math.max(min, integer ? Math.round(snapped) : snapped));
  };
  return (
    <div className="sg-num">
      {scale.kind === 'linear' ? (
        <input
          type="range"
          aria-label={name}
          min={min}
          max={max}
          step={integer ? 1 : 'any'}
          value={value}
          disabled={disabled}
          onPointerDown={gesture.start}
          onBlur={gesture.end}
          onChange={(e) => {
            setError(onChange(snap(Number(e.target.value))));
          }}
        />
      ) : (
        // Positions, not values: the value is spread over the slider logarithmically.
        <input
          type="range"
          aria-label={name}
          aria-valuetext={formatNumber(value)}
          title={`${name}: ${scale.kind === 'log' ? 'logarithmic' : 'fine near 0, coarse far out'} slider, ${min} to ${max}`}
          data-scale={scale.kind}
          min={0}
          max={SLIDER_STEPS}
          step={1}
          value={Math.round(toPosition(scale, value) * SLIDER_STEPS)}
          disabled={disabled}
          onPointerDown={gesture.start}
          onBlur={gesture.end}
          onChange={(e) => {
            const v = fromPosition(scale, Number(e.target.value) / SLIDER_STEPS);
            setError(onChange(integer ? Math.round(v) : v));
          }}
        />
      )}
      <input
        type="text"
        inputMode="decimal"
        className={`sg-num-entry${error ? ' is-invalid' : ''}`}
        aria-label={`${name} value`}
        aria-invalid={error ? true : undefined}
        title={error ?? `${name}: ${min} to ${max}`}
        value={text}
        disabled={disabled}
        onFocus={() => setEditing(true)}
        onChange={(e) => setText(e.target.value)}
        onBlur={() => {
          setEditing(false);
          commit();
        }}
        onKeyDown={onKey}
      />
      {error && (
        <div className="sg-field-error" role="alert">
          {error}
        </div>
      )}
    </div>
  );
}

function decimalsOf(step: number): number {
  const text = String(step);
  const e = /e-(\d+)$/.exec(text);
  if (e) return Number(e[1]);
  const dot = text.indexOf('.');
  return dot < 0 ? 0 : text.length - dot - 1;
}
