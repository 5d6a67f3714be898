/**
 * How a slider's position maps to a param's value. A range that spans decades (radius 0.001..100)
 * is useless linearly: 1 sits 1% from the left. Such ranges get a logarithmic slider when the range
 * is positive, or a soft one (symmetric log around 0) when it includes 0, so that small values get
 * most of the travel and the hard ends stay reachable.
 */
export type SliderScale =
  | { kind: 'linear'; min: number; max: number }
  | { kind: 'log'; min: number; max: number }
  | { kind: 'soft'; min: number; max: number; knee: number };

/** Slider positions per scale: fine enough for 3 significant digits over 5 decades. */
export const SLIDER_STEPS = 1000;

/** A range spans decades when its largest magnitude is this many times its resolution. */
const DECADES_RATIO = 1000;

/** What sliderScaleFor reads of a param or option. */
export interface ScaleHint {
  min: number;
  max: number;
  step?: number;
  integer?: boolean;
  /** The catalog's or option table's suggestion; when absent the range decides. */
  log?: boolean;
}

/**
 * The scale for a range: `log` when suggested or when a positive range spans 3 decades from its
 * minimum; `soft` for ranges through 0 whose magnitude is 1000 steps or more; else linear. Integer
 * ranges (loop counts) stay linear unless suggested.
 */
export function sliderScaleFor({ min, max, step, integer, log }: ScaleHint): SliderScale {
  const knee = step && step > 0 ? step : 0.01;
  const wide = min > 0 ? max / min >= DECADES_RATIO : Math.max(Math.abs(min), Math.abs(max)) / knee >= DECADES_RATIO;
  if (log === false || (log === undefined && (integer || !wide))) return { kind: 'linear', min, max };
  return min > 0 ? { kind: 'log', min, max } : { kind: 'soft', min, max, knee };
}

/** Symmetric log: linear near 0 (within `knee`), logarithmic beyond (Webber, "A bi-symmetric log transformation for wide-range data", 2013). */
const symlog = (v: number, knee: number) => Math.sign(v) * Math.log1p(Math.abs(v) / knee);
const symexp = (u: number, knee: number) => Math.sign(u) * knee * Math.expm1(Math.abs(u));

/** Slider position 0..1 for `value` (clamped into the range). */
export function toPosition(s: SliderScale, value: number): number {
  const v = Math.min(s.max, Math.max(s.min, value));
  let t: number;
  if (s.kind === 'log') t = Math.log(v / s.min) / Math.log(s.max / s.min);
  else if (s.kind === 'soft')
    t = (symlog(v, s.knee) - symlog(s.min, s.knee)) / (symlog(s.max, s.knee) - symlog(s.min, s.knee));
  else t = s.max > s.min ? (v - s.min) / (s.max - s.min) : 0;
  return Number.isFinite(t) ? Math.min(1, Math.max(0, t)) : 0;
}

/**
 * The value at slider position `t` (0..1). Non-linear scales round to 3 significant digits (a step
 * of 0.01 would make everything below 0.01 unreachable), clamped to the range.
 */
export function fromPosition(s: SliderScale, t: number): number {
  let v: number;
  if (s.kind === 'log') v = s.min * Math.pow(s.max / s.min, t);
  else if (s.kind === 'soft') {
    const lo = symlog(s.min, s.knee);
    v = symexp(lo + t * (symlog(s.max, s.knee) - lo), s.knee);
    if (Math.abs(v) < s.knee / 2) v = 0;
  } else return s.min + t * (s.max - s.min);
  v = Number(v.toPrecision(3));
  return Math.min(s.max, Math.max(s.min, v));
}
