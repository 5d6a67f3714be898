import type { Vec3 } from '@sdfgraph/graph';

/** Colours are stored as linear RGB 0..1; colour pickers speak sRGB hex. */
const toSrgb = (c: number) => (c <= 0.0031308 ? 12.92 * c : 1.055 * Math.pow(c, 1 / 2.4) - 0.055);
const toLinear = (c: number) => (c <= 0.04045 ? c / 12.92 : Math.pow((c + 0.055) / 1.055, 2.4));

/** Linear RGB -> "#rrggbb" (sRGB). */
export function linearToHex(v: readonly number[]): string {
  return (
    '#' +
    v
      .slice(0, 3)
      .map((c) =>
        Math.round(Math.min(1, Math.max(0, toSrgb(c))) * 255)
          .toString(16)
          .padStart(2, '0'),
      )
      .join('')
  );
}

/** "#rrggbb" (sRGB) -> linear RGB, rounded to 4 decimals; null for anything else. */
export function hexToLinear(hex: string): Vec3 | null {
  const m = /^#([0-9a-f]{2})([0-9a-f]{2})([0-9a-f]{2})$/i.exec(hex);
  if (!m) return null;
  return [m[1], m[2], m[3]].map((h) => Math.round(toLinear(parseInt(h, 16) / 255) * 1e4) / 1e4) as Vec3;
}

/**
 * Reads a typed colour: "#rrggbb" or "#rgb", the "#" optional, any case, spaces around ignored.
 * Returns it as "#rrggbb" (lower case), or null when it is not a hex colour.
 */
export function parseHexColor(text: string): string | null {
  const m = /^#?([0-9a-f]{3}|[0-9a-f]{6})$/i.exec(text.trim());
  if (!m) return null;
  const h = m[1].length === 3 ? [...m[1]].map((c) => c + c).join('') : m[1];
  return `#${h.toLowerCase()}`;
}
