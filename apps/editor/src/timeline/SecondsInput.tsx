import { useEffect, useState } from 'react';

interface Props {
  label: string;
  value: number;
  min?: number;
  max?: number;
  disabled?: boolean;
  /** Returns null when taken, or why not (shown under the field until the next edit). */
  onCommit(value: number): string | null;
}

const show = (v: number) => String(Math.round(v * 1000) / 1000);

/** A seconds field that commits on Enter or leaving it, so typing "1.5" is one edit, not three. */
export function SecondsInput({ label, value, min = 0, max, disabled, onCommit }: Props) {
  const [text, setText] = useState(show(value));
  const [editing, setEditing] = useState(false);
  const [error, setError] = useState<string | null>(null);
  useEffect(() => {
    if (!editing) setText(show(value));
  }, [value, editing]);
  const commit = () => {
    const n = Number(text.trim());
    const problem =
      text.trim() === '' || !Number.isFinite(n) ? 'Enter a number of seconds.' : n === value ? null : onCommit(n);
    setError(problem);
    // Taken: the field shows what was typed, tidied (the value prop catches up on the next render).
    if (!problem && Number.isFinite(n)) setText(show(n));
  };
  return (
    <label className="sg-seconds" title={error ?? undefined}>
      <span>{label}</span>
      <input
        type="number"
        aria-label={label}
        aria-invalid={error ? true : undefined}
        step={0.05}
        min={min}
        max={max}
        value={text}
        disabled={disabled}
        onFocus={() => setEditing(true)}
        onBlur={() => {
          setEditing(false);
          commit();
        }}
        onChange={(e) => setText(e.target.value)}
        onKeyDown={(e) => {
          if (e.key === 'Enter') commit();
        }}
      />
    </label>
  );
}
