import type { ParamSpec } from './signature.js';
import type { ParamValue } from './types.js';

/** Returns why `value` is not acceptable for `spec`, or null when it is. */
export function checkParam(spec: ParamSpec, value: ParamValue): string | null {
  switch (spec.type) {
    case 'float':
    case 'int':
      if (typeof value !== 'number') return `must be a number`;
      if (spec.type === 'int' && !Number.isInteger(value)) return `must be a whole number`;
      if (value < spec.min || value > spec.max) return `must be between ${spec.min} and ${spec.max} (got ${value})`;
      return null;
    case 'bool':
      return typeof value === 'boolean' ? null : 'must be true or false';
    case 'enum':
      return typeof value === 'string' && spec.options.includes(value)
        ? null
        : `must be one of ${spec.options.map((o) => `"${o}"`).join(', ')}`;
    case 'vec3':
    case 'color': {
      if (!Array.isArray(value) || value.length !== 3) return 'must be a list of three numbers';
      const [lo, hi] = spec.type === 'color' ? [0, 1] : [spec.min ?? -Infinity, spec.max ?? Infinity];
      if (value.some((c) => c < lo || c > hi)) return `must have every component between ${lo} and ${hi}`;
      return null;
    }
  }
}
