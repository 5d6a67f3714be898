import { z } from 'zod';
import { LIMITS } from './limits.js';

/**
 * What a scene file's `render` block may hold: every renderer option with its type and allowed
 * values. The renderer's options table (packages/renderer/src/options.ts) adds labels, help text,
 * defaults and what each option drives; its tests check that both name the same options with the
 * same types, ranges and choices. It lives here because the format validator needs it and the graph
 * package cannot import the renderer.
 */
export type RenderSettingSpec =
  | { type: 'float' | 'int'; min: number; max: number; choices?: readonly number[] }
  | { type: 'bool' }
  | { type: 'enum'; options: readonly string[] }
  /** `vec3` is a direction (any length but zero); `color` is linear RGB with components 0..1. */
  | { type: 'vec3' | 'color' };

const float = (min: number, max: number) => ({ type: 'float', min, max }) as const;
const int = (min: number, max: number) => ({ type: 'int', min, max }) as const;
const bool = { type: 'bool' } as const;
const color = { type: 'color' } as const;

/** The render block's options, in the renderer table's order. */
export const RENDER_SETTINGS = {
  mode: { type: 'enum', options: ['color', 'depth', 'steps', 'normals', 'quality'] },
  classic: bool,
  maxSteps: int(1, 4096),
  epsilon: float(1e-6, 0.1),
  maxDistance: float(1, 10000),
  smoothing: float(0.1, 1),
  overRelaxation: float(1, 2),
  coneEpsilon: bool,
  bounds: { type: 'enum', options: ['auto', 'on', 'off'] },
  depthRange: float(0.01, 10000),
  stepsRange: float(1, 4096),
  lighting: { type: 'enum', options: ['classic', 'pbr'] },
  lightDirection: { type: 'vec3' },
  lightColor: color,
  ambient: float(0, 1),
  diffuse: float(0, 2),
  specular: float(0, 2),
  shininess: float(1, 512),
  background: color,
  sky: bool,
  skyHorizon: color,
  skyZenith: color,
  fogDensity: float(0, 1),
  fogColor: color,
  aoStrength: float(0, 20),
  aoStep: float(0.005, 2),
  sssStrength: float(0, 5),
  sssStep: float(0.005, 2),
  sssColor: color,
  shadows: bool,
  shadowSoftness: float(1, 256),
  shadowSteps: int(1, 4096),
  shadowMaxDistance: float(0.1, 10000),
  glowStrength: float(0, 5),
  glowRadius: float(0.005, 5),
  glowColor: color,
  aperture: float(0, 2),
  focusDistance: float(0, 10000),
  gamma: float(1, 3),
  reflectionBounces: int(0, 3),
  aaSamples: { type: 'int', min: 1, max: 9, choices: [1, 4, 9] },
  countEvals: bool,
  maxStepsCap: int(1, 4096),
  accumulate: bool,
  maxFrames: int(1, 4096),
  adaptiveResolution: bool,
  minScale: float(0.125, 1),
  frameBudgetMs: float(1, 1000),
  pixelRatio: float(0.25, 4),
  controls: { type: 'enum', options: ['turntable', 'trackball', 'orbit', 'none'] },
} as const satisfies Record<string, RenderSettingSpec>;

/** The name of a render option. */
export type RenderSettingKey = keyof typeof RENDER_SETTINGS;

/** Quotes text from the file: JSON-escaped and cut to 64 characters. */
const quote = (text: string): string => JSON.stringify(text.length > 64 ? `${text.slice(0, 64)}…` : text);

/** What a refused value was, for the end of a message: `(got -5)`, `(got "colour")` or `(found string)`. */
function shown(input: unknown): string {
  if (typeof input === 'number') return Number.isFinite(input) ? ` (got ${input})` : ` (found ${input})`;
  if (typeof input === 'string') return ` (got ${quote(input)})`;
  if (typeof input === 'boolean') return ` (got ${input})`;
  return ` (found ${input === null ? 'null' : Array.isArray(input) ? 'a list' : typeof input === 'object' ? 'an object' : typeof input})`;
}

const list = (items: readonly string[]): string =>
  items.length < 2 ? items.join('') : `${items.slice(0, -1).join(', ')} or ${items[items.length - 1]}`;

/** The zod schema of one option; each message says what is allowed and what was found. */
function optionSchema(spec: RenderSettingSpec): z.ZodType {
  const must = (allowed: string) => ({ error: (iss: { input?: unknown }) => `must be ${allowed}${shown(iss.input)}` });
  switch (spec.type) {
    case 'bool':
      return z.boolean(must('true or false'));
    case 'enum':
      return z.enum(
        spec.options as [string, ...string[]],
        must(`one of ${spec.options.map((o) => `"${o}"`).join(', ')}`),
      );
    case 'float':
    case 'int': {
      if (spec.choices) return z.literal(spec.choices as number[], must(list(spec.choices.map(String))));
      const allowed = must(`${spec.type === 'int' ? 'a whole number' : 'a number'} from ${spec.min} to ${spec.max}`);
      const n = z.number(allowed);
      return (spec.type === 'int' ? n.int(allowed) : n).min(spec.min, allowed).max(spec.max, allowed);
    }
    case 'color': {
      const component = must('a number from 0 to 1');
      const c = z.number(component).min(0, component).max(1, component);
      return z.tuple([c, c, c], must('a colour [r, g, b] with each component from 0 to 1'));
    }
    case 'vec3': {
      const limit = LIMITS.maxAbsNumber;
      const component = must(`a number from -${limit} to ${limit}`);
      const c = z.number(component).min(-limit, component).max(limit, component);
      return z
        .tuple([c, c, c], must('a direction [x, y, z]'))
        .refine((v) => v.some((x) => x !== 0), { error: 'must not be [0, 0, 0]: a direction needs a length' });
    }
  }
}

/** The `render` block: only the known options, each checked against its type and range. */
export const renderSettingsSchema = z.strictObject(renderShape());

function renderShape(): Record<RenderSettingKey, z.ZodOptional> {
  const shape = {} as Record<RenderSettingKey, z.ZodOptional>;
  for (const key of Object.keys(RENDER_SETTINGS) as RenderSettingKey[])
    shape[key] = optionSchema(RENDER_SETTINGS[key]).optional();
  return shape;
}

/** The message for an unknown key of the render block, with the nearest known option when one is close. */
export function unknownRenderOption(key: string): string {
  const near = nearestOption(key);
  return `Render option ${quote(key)} is unknown; ${near ? `the nearest option is "${near}"` : 'docs/format.md lists the render options'}.`;
}

/** A known option one or two edits away (or that the key begins), ignoring case; null when none is. */
function nearestOption(key: string): string | null {
  if (key.length > LIMITS.idLength || key.length === 0) return null;
  const k = key.toLowerCase();
  let best: { name: string; d: number } | null = null;
  for (const name of Object.keys(RENDER_SETTINGS)) {
    const n = name.toLowerCase();
    const d = k.length >= 4 && n.startsWith(k) ? 1 : editDistance(k, n);
    if (d <= 2 && (!best || d < best.d)) best = { name, d };
  }
  return best?.name ?? null;
}

/** Levenshtein distance by the Wagner-Fischer dynamic programme (one row kept). */
function editDistance(a: string, b: string): number {
  let row = Array.from({ length: b.length + 1 }, (_, j) => j);
  for (let i = 1; i <= a.length; i++) {
    const next = [i];
    for (let j = 1; j <= b.length; j++)
      next[j] = Math.min(row[j] + 1, next[j - 1] + 1, row[j - 1] + (a[i - 1] === b[j - 1] ? 0 : 1));
    row = next;
  }
  return row[b.length];
}
