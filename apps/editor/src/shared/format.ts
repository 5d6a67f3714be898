import type { ParamSpec, ParamValue } from '@sdfgraph/graph';

/** A number as the canvas and inspector show it: at most 3 decimals, no trailing zeros past 2. */
export function formatNumber(n: number): string {
  if (!Number.isFinite(n)) return String(n);
  if (Number.isInteger(n)) return String(n);
  const abs = Math.abs(n);
  const digits = abs >= 100 ? 1 : abs >= 0.01 ? 2 : 4;
  return n.toFixed(digits);
}

/** A param value as short text, e.g. `0.80`, `0.5 0.5 0.5`, `on`, `round`. */
export function formatParam(spec: ParamSpec, value: ParamValue): string {
  if (Array.isArray(value)) return value.map(formatNumber).join(' ');
  if (typeof value === 'number') return spec.type === 'int' ? String(Math.round(value)) : formatNumber(value);
  if (typeof value === 'boolean') return value ? 'on' : 'off';
  return String(value);
}
