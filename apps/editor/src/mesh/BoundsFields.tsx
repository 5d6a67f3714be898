import type { Box } from '@sdfgraph/mesh';

/** The six bound fields as typed (min x, y, z, then max x, y, z), so half-typed numbers survive. */
export type BoundsText = [string, string, string, string, string, string];

const AXES = ['x', 'y', 'z'] as const;

/** The text of a box, rounded for reading (4 decimals is far below any mesh cell). */
export function boundsText(box: Box | null): BoundsText {
  const f = (v: number) => String(Math.round(v * 1e4) / 1e4);
  return box ? ([...box.min.map(f), ...box.max.map(f)] as BoundsText) : ['', '', '', '', '', ''];
}

/** The box the fields describe, or the first problem with them, naming the field. */
export function parseBounds(text: BoundsText): { box: Box } | { error: string } {
  const v = text.map((t) => (t.trim() === '' ? NaN : Number(t)));
  for (let i = 0; i < 6; i++) {
    if (!Number.isFinite(v[i]))
      return { error: `Bounds: ${i < 3 ? 'min' : 'max'} ${AXES[i % 3]} must be a number (it is "${text[i]}").` };
  }
  for (let a = 0; a < 3; a++) {
    if (!(v[a + 3] > v[a]))
      return { error: `Bounds: max ${AXES[a]} (${v[a + 3]}) must be greater than min ${AXES[a]} (${v[a]}).` };
  }
  return { box: { min: [v[0], v[1], v[2]], max: [v[3], v[4], v[5]] } };
}

/** Min and max rows of x, y, z inputs. */
export function BoundsFields({
  value,
  onChange,
  disabled,
}: {
  value: BoundsText;
  onChange(next: BoundsText): void;
  disabled?: boolean;
}) {
  const row = (label: 'min' | 'max', offset: number) => (
    <div className="sg-field">
      <span className="sg-field-name">bounds {label}</span>
      <span className="sg-bounds-row">
        {AXES.map((axis, a) => (
          <input
            key={axis}
            type="number"
            step="any"
            disabled={disabled}
            value={value[offset + a]}
            aria-label={`Bounds ${label} ${axis}`}
            onChange={(e) => {
              const next = [...value] as BoundsText;
              next[offset + a] = e.target.value;
              onChange(next);
            }}
          />
        ))}
      </span>
    </div>
  );
  return (
    <>
      {row('min', 0)}
      {row('max', 3)}
    </>
  );
}
