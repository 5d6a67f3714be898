import {
  DEFAULT_FEATURES,
  RENDER_MODES,
  TEMPLATE_UNIFORMS,
  normalizeFeatures,
  type RenderMode,
  type ShaderFeatures,
} from '@sdfgraph/compiler';
import type { Light, RenderSettings, Vec3 } from '@sdfgraph/graph';
import { lightFeatures } from './lights.js';

/**
 * Renderer options: one typed table with defaults, ranges and a line of help each, from which the
 * editor builds its controls. Options backed by a template uniform take their default from
 * shaders/raymarch/uniforms.glsl (the one place the shadertoy export also reads); options that
 * choose code are features of the shader's variant (featuresOf: a recompile, which the renderer's
 * program cache makes free when flipping back); the rest steer the renderer itself.
 */

export { RENDER_MODES, type RenderMode };

/** Every renderer option. */
export interface RenderOptions {
  mode: RenderMode;
  classic: boolean;
  maxSteps: number;
  epsilon: number;
  maxDistance: number;
  smoothing: number;
  overRelaxation: number;
  coneEpsilon: boolean;
  bounds: 'auto' | 'on' | 'off';
  depthRange: number;
  stepsRange: number;
  lighting: 'classic' | 'pbr';
  lightDirection: Vec3;
  lightColor: Vec3;
  ambient: number;
  diffuse: number;
  specular: number;
  shininess: number;
  background: Vec3;
  sky: boolean;
  skyHorizon: Vec3;
  skyZenith: Vec3;
  fogDensity: number;
  fogColor: Vec3;
  aoStrength: number;
  aoStep: number;
  sssStrength: number;
  sssStep: number;
  sssColor: Vec3;
  shadows: boolean;
  shadowSoftness: number;
  shadowSteps: number;
  shadowMaxDistance: number;
  glowStrength: number;
  glowRadius: number;
  glowColor: Vec3;
  aperture: number;
  focusDistance: number;
  gamma: number;
  reflectionBounces: number;
  aaSamples: number;
  countEvals: boolean;
  maxStepsCap: number;
  accumulate: boolean;
  maxFrames: number;
  adaptiveResolution: boolean;
  minScale: number;
  frameBudgetMs: number;
  pixelRatio: number;
  controls: 'turntable' | 'trackball' | 'orbit' | 'none';
}

export type OptionGroup = 'view' | 'march' | 'lighting' | 'effects' | 'lens' | 'quality' | 'renderer';

interface BaseSpec {
  label: string;
  group: OptionGroup;
  doc: string;
  /** The template uniform this option sets (its default comes from uniforms.glsl). */
  uniform?: string;
  /** The shader feature this option is (changing it recompiles; its default is DEFAULT_FEATURES'). */
  feature?: keyof ShaderFeatures;
}
interface NumberSpec extends BaseSpec {
  type: 'float' | 'int';
  min: number;
  max: number;
  step?: number;
  /** Suggests a logarithmic slider. */
  log?: boolean;
  /** The only values allowed (snapped to the nearest). */
  choices?: readonly number[];
  default?: number;
}
interface BoolSpec extends BaseSpec {
  type: 'bool';
  default?: boolean;
}
interface EnumSpec<V extends string> extends BaseSpec {
  type: 'enum';
  options: readonly V[];
  default?: V;
}
interface VecSpec extends BaseSpec {
  type: 'vec3' | 'color';
  default?: Vec3;
}
type SpecFor<V> = [V] extends [boolean]
  ? BoolSpec
  : [V] extends [number]
    ? NumberSpec
    : [V] extends [Vec3]
      ? VecSpec
      : [V] extends [string]
        ? EnumSpec<V>
        : never;

/** One row of the options table, with its default resolved. */
export type OptionDescription = { key: keyof RenderOptions; default: RenderOptions[keyof RenderOptions] } & (
  NumberSpec | BoolSpec | EnumSpec<string> | VecSpec
);

const SPECS: { [K in keyof RenderOptions]: SpecFor<RenderOptions[K]> } = {
  mode: {
    type: 'enum',
    options: RENDER_MODES,
    feature: 'mode',
    label: 'Mode',
    group: 'view',
    doc: 'Output: shaded colour, depth, march steps, normals or distance quality (| |grad f| - 1 |) (paper 3.3.2).',
  },
  classic: {
    type: 'bool',
    feature: 'classic',
    label: 'Classic march',
    group: 'march',
    doc: "The paper's march exactly: step 0.7, fixed epsilon, one bounding sphere; no over-relaxation or cone.",
  },
  maxSteps: {
    type: 'int',
    min: 1,
    max: 4096,
    uniform: 'sg_maxSteps',
    label: 'Max steps',
    group: 'march',
    doc: 'Steps before a ray gives up (capped by maxStepsCap).',
  },
  epsilon: {
    type: 'float',
    min: 1e-6,
    max: 0.1,
    log: true,
    uniform: 'sg_epsilon',
    label: 'Hit epsilon',
    group: 'march',
    doc: "A ray hits when the distance falls below this (the fast march's; the classic march keeps the paper's fixed 0.001).",
  },
  maxDistance: {
    type: 'float',
    min: 1,
    max: 10000,
    log: true,
    uniform: 'sg_maxDist',
    label: 'Max distance',
    group: 'march',
    doc: 'Rays stop at this distance.',
  },
  smoothing: {
    type: 'float',
    min: 0.1,
    max: 1,
    step: 0.01,
    uniform: 'sg_smoothing',
    label: 'Smoothing',
    group: 'march',
    doc: 'Fraction of the safe distance stepped; lower removes ripples at the cost of steps (paper 3.3.1).',
  },
  overRelaxation: {
    type: 'float',
    min: 1,
    max: 2,
    step: 0.01,
    uniform: 'sg_overRelax',
    label: 'Over-relaxation',
    group: 'march',
    doc:
      'Largest over-relaxation: each step takes up to this many times the distance (2 / (1 + slope) from the last ' +
      'two steps), falling back when spheres stop overlapping; 1 = off (Keinert et al. 2014; Balint and Valasek ' +
      '2018).',
  },
  coneEpsilon: {
    type: 'bool',
    feature: 'coneEpsilon',
    label: 'Pixel cone epsilon',
    group: 'march',
    doc: 'Hit epsilon grows with the pixel footprint, so far and grazing rays stop sooner; silhouettes grow by half a pixel (Keinert et al. 2014).',
  },
  bounds: {
    type: 'enum',
    options: ['auto', 'on', 'off'],
    feature: 'bounds',
    label: 'Bounding sphere',
    group: 'march',
    doc: 'March only inside the scene bounding sphere (paper 3.3.3); auto = on for bounded scenes.',
  },
  depthRange: {
    type: 'float',
    min: 0.01,
    max: 10000,
    log: true,
    uniform: 'sg_depthRange',
    label: 'Depth range',
    group: 'view',
    doc: 'Distance shown as white in depth mode.',
  },
  stepsRange: {
    type: 'float',
    min: 1,
    max: 4096,
    uniform: 'sg_stepsRange',
    label: 'Steps legend',
    group: 'view',
    doc: 'Step count at the top (red) of the steps heat map.',
  },
  lighting: {
    type: 'enum',
    options: ['classic', 'pbr'],
    feature: 'lighting',
    label: 'Lighting model',
    group: 'lighting',
    doc:
      "Classic: the paper's Phong model, equation (1) (3.5.1); pbr: physically based, GGX / Cook-Torrance specular " +
      "with Schlick Fresnel and energy-conserving diffuse, driven by the materials' roughness and metalness.",
  },
  lightDirection: {
    type: 'vec3',
    uniform: 'sg_lightDir',
    label: 'Light direction',
    group: 'lighting',
    doc: 'Direction towards the (directional) light.',
  },
  lightColor: {
    type: 'color',
    uniform: 'sg_lightColor',
    label: 'Light colour',
    group: 'lighting',
    doc: 'Light intensity I_L of equation (1).',
  },
  ambient: {
    type: 'float',
    min: 0,
    max: 1,
    step: 0.01,
    uniform: 'sg_ambient',
    label: 'Ambient',
    group: 'lighting',
    doc: 'k_a of equation (1).',
  },
  diffuse: {
    type: 'float',
    min: 0,
    max: 2,
    step: 0.01,
    uniform: 'sg_diffuse',
    label: 'Diffuse',
    group: 'lighting',
    doc: 'k_d of equation (1).',
  },
  specular: {
    type: 'float',
    min: 0,
    max: 2,
    step: 0.01,
    uniform: 'sg_specular',
    label: 'Specular',
    group: 'lighting',
    doc: 'k_s of equation (1).',
  },
  shininess: {
    type: 'float',
    min: 1,
    max: 512,
    log: true,
    uniform: 'sg_shininess',
    label: 'Shininess',
    group: 'lighting',
    doc: 'Specular exponent n of equation (1).',
  },
  background: {
    type: 'color',
    uniform: 'sg_background',
    label: 'Background',
    group: 'lighting',
    doc: 'Colour of rays that hit nothing (without a sky).',
  },
  sky: {
    type: 'bool',
    feature: 'sky',
    label: 'Sky',
    group: 'lighting',
    doc: 'A gradient sky from horizon to zenith as background, which also colours the ambient light.',
  },
  skyHorizon: {
    type: 'color',
    uniform: 'sg_skyHorizon',
    label: 'Sky horizon',
    group: 'lighting',
    doc: 'Colour of the sky at the horizon.',
  },
  skyZenith: {
    type: 'color',
    uniform: 'sg_skyZenith',
    label: 'Sky zenith',
    group: 'lighting',
    doc: 'Colour of the sky overhead.',
  },
  fogDensity: {
    type: 'float',
    min: 0,
    max: 1,
    step: 0.005,
    uniform: 'sg_fogDensity',
    label: 'Fog density',
    group: 'effects',
    doc: 'fog(x) = exp(-density x); 0 = off (paper 3.5.3).',
  },
  fogColor: {
    type: 'color',
    uniform: 'sg_fogColor',
    label: 'Fog colour',
    group: 'effects',
    doc: 'Colour far surfaces fade to.',
  },
  aoStrength: {
    type: 'float',
    min: 0,
    max: 20,
    step: 0.1,
    uniform: 'sg_aoStrength',
    label: 'AO strength',
    group: 'effects',
    doc: 'k of equation (3); 0 = off (paper 3.5.4).',
  },
  aoStep: {
    type: 'float',
    min: 0.005,
    max: 2,
    log: true,
    uniform: 'sg_aoStep',
    label: 'AO step',
    group: 'effects',
    doc: 'Sample spacing delta of equation (3).',
  },
  sssStrength: {
    type: 'float',
    min: 0,
    max: 5,
    step: 0.05,
    uniform: 'sg_sssStrength',
    label: 'Subsurface',
    group: 'effects',
    doc: 'Subsurface scattering strength; 0 = off (paper 3.5.5).',
  },
  sssStep: {
    type: 'float',
    min: 0.005,
    max: 2,
    log: true,
    uniform: 'sg_sssStep',
    label: 'Subsurface step',
    group: 'effects',
    doc: 'Sample spacing along the ray into the surface.',
  },
  sssColor: {
    type: 'color',
    uniform: 'sg_sssColor',
    label: 'Subsurface colour',
    group: 'effects',
    doc: 'Colour of the scattered light.',
  },
  shadows: {
    type: 'bool',
    feature: 'shadows',
    label: 'Soft shadows',
    group: 'effects',
    doc: 'March towards the light for shadows (paper 3.5.6).',
  },
  shadowSoftness: {
    type: 'float',
    min: 1,
    max: 256,
    log: true,
    uniform: 'sg_shadowK',
    label: 'Shadow hardness k',
    group: 'effects',
    doc: 'Penumbra factor: small is soft, large is hard.',
  },
  shadowSteps: {
    type: 'int',
    min: 1,
    max: 4096,
    uniform: 'sg_shadowSteps',
    label: 'Shadow steps',
    group: 'effects',
    doc: 'Step limit of the shadow march (capped by maxStepsCap).',
  },
  shadowMaxDistance: {
    type: 'float',
    min: 0.1,
    max: 10000,
    log: true,
    uniform: 'sg_shadowMaxDist',
    label: 'Shadow distance',
    group: 'effects',
    doc: 'How far the shadow ray looks for occluders.',
  },
  glowStrength: {
    type: 'float',
    min: 0,
    max: 5,
    step: 0.05,
    uniform: 'sg_glowStrength',
    label: 'Glow',
    group: 'effects',
    doc: 'Glow around surfaces from near misses of the primary ray; 0 = off.',
  },
  glowRadius: {
    type: 'float',
    min: 0.005,
    max: 5,
    log: true,
    uniform: 'sg_glowRadius',
    label: 'Glow radius',
    group: 'effects',
    doc: 'Distance over which the glow fades.',
  },
  glowColor: {
    type: 'color',
    uniform: 'sg_glowColor',
    label: 'Glow colour',
    group: 'effects',
    doc: 'Colour of the glow.',
  },
  aperture: {
    type: 'float',
    min: 0,
    max: 2,
    step: 0.005,
    uniform: 'sg_aperture',
    label: 'Aperture',
    group: 'lens',
    doc: 'Lens radius for depth of field; 0 = pinhole. Converges over accumulated frames.',
  },
  focusDistance: {
    type: 'float',
    min: 0,
    max: 10000,
    log: true,
    uniform: 'sg_focusDist',
    label: 'Focus distance',
    group: 'lens',
    doc: 'Distance in focus along the view axis; 0 = the camera target. See focusAt().',
  },
  gamma: {
    type: 'float',
    min: 1,
    max: 3,
    step: 0.05,
    uniform: 'sg_gamma',
    label: 'Gamma',
    group: 'view',
    doc: 'Display gamma in colour mode; 1 = none.',
  },
  reflectionBounces: {
    type: 'int',
    min: 0,
    max: 3,
    feature: 'reflectionBounces',
    label: 'Reflection bounces',
    group: 'effects',
    doc: 'Mirror reflection depth (paper 3.5.2); changes shader code.',
  },
  aaSamples: {
    type: 'int',
    min: 1,
    max: 9,
    choices: [1, 4, 9],
    feature: 'aaSamples',
    label: 'Supersampling',
    group: 'quality',
    doc: 'Samples per pixel per frame (grid); changes shader code.',
  },
  countEvals: {
    type: 'bool',
    feature: 'countEvals',
    label: 'Count evaluations',
    group: 'quality',
    doc: 'Output the number of distance evaluations per pixel as R + 256 G + 65536 B (benchmark).',
  },
  maxStepsCap: {
    type: 'int',
    min: 1,
    max: 4096,
    feature: 'maxStepsCap',
    label: 'Step cap',
    group: 'quality',
    doc: 'Compile-time loop bound for every march; changes shader code.',
  },
  accumulate: {
    type: 'bool',
    default: true,
    label: 'Progressive',
    group: 'renderer',
    doc: 'While the view is still, blend jittered frames for anti-aliasing and depth of field.',
  },
  maxFrames: {
    type: 'int',
    min: 1,
    max: 4096,
    default: 64,
    label: 'Frames to accumulate',
    group: 'renderer',
    doc: 'Progressive accumulation stops (and rendering idles) after this many frames.',
  },
  adaptiveResolution: {
    type: 'bool',
    default: true,
    label: 'Adaptive resolution',
    group: 'renderer',
    doc:
      'Lower the render scale when frames exceed the budget (while moving) or four times it (while still); a new ' +
      'shader or new options are first timed at 1/16 scale, so no frame freezes the page.',
  },
  minScale: {
    type: 'float',
    min: 0.125,
    max: 1,
    step: 0.0625,
    default: 0.35,
    label: 'Minimum scale',
    group: 'renderer',
    doc:
      'Lowest render scale adaptive resolution trades for speed; only a scene whose frames would still take over ' +
      'four times the budget goes lower (to 1/16).',
  },
  frameBudgetMs: {
    type: 'float',
    min: 1,
    max: 1000,
    default: 33,
    label: 'Frame budget (ms)',
    group: 'renderer',
    doc: 'Target frame time for adaptive resolution.',
  },
  pixelRatio: {
    type: 'float',
    min: 0.25,
    max: 4,
    step: 0.25,
    default: 1,
    label: 'Pixel ratio',
    group: 'renderer',
    doc: 'Drawing-buffer pixels per CSS pixel (setSize).',
  },
  controls: {
    type: 'enum',
    options: ['turntable', 'trackball', 'orbit', 'none'],
    default: 'turntable',
    label: 'Camera controls',
    group: 'renderer',
    doc:
      "Turntable: up stays up and the camera stays above the ground plane; trackball: the paper's free rotation " +
      "(3.2), which can roll and go under the ground; three's OrbitControls; or none.",
  },
};

function uniformDefault(name: string): number[] {
  const u = TEMPLATE_UNIFORMS.find((x) => x.name === name);
  if (!u || u.shadertoy !== undefined) throw new Error(`renderer option refers to unknown template uniform ${name}`);
  return u.value;
}

function resolveDefault(
  spec: SpecFor<unknown> | NumberSpec | BoolSpec | EnumSpec<string> | VecSpec,
): RenderOptions[keyof RenderOptions] {
  const s = spec as NumberSpec | BoolSpec | EnumSpec<string> | VecSpec;
  if (s.feature) return DEFAULT_FEATURES[s.feature];
  if (s.default !== undefined) return s.default as RenderOptions[keyof RenderOptions];
  if (!s.uniform) throw new Error(`option ${s.label} has no default`);
  const v = uniformDefault(s.uniform);
  switch (s.type) {
    case 'bool':
      return v[0] !== 0;
    case 'enum':
      return s.options[v[0]] as RenderOptions[keyof RenderOptions];
    case 'vec3':
    case 'color':
      return [v[0], v[1], v[2]];
    default:
      return v[0];
  }
}

/** The options table, in display order, with resolved defaults: build editor controls from this. */
export const RENDER_OPTION_TABLE: readonly OptionDescription[] = (Object.keys(SPECS) as (keyof RenderOptions)[]).map(
  (key) => ({ ...SPECS[key], key, default: resolveDefault(SPECS[key]) }) as OptionDescription,
);

/** Every option at its default. */
export const DEFAULT_RENDER_OPTIONS: Readonly<RenderOptions> = Object.freeze(
  Object.fromEntries(RENDER_OPTION_TABLE.map((d) => [d.key, d.default])) as unknown as RenderOptions,
);

function clampValue(d: OptionDescription, value: unknown, fallback: unknown): unknown {
  switch (d.type) {
    case 'bool':
      return typeof value === 'boolean' ? value : typeof value === 'number' ? value !== 0 : fallback;
    case 'enum':
      return typeof value === 'string' && d.options.includes(value) ? value : fallback;
    case 'vec3':
    case 'color': {
      if (
        !Array.isArray(value) ||
        value.length !== 3 ||
        !value.every((c) => typeof c === 'number' && Number.isFinite(c))
      )
        return fallback;
      const v = value.map((c: number) =>
        d.type === 'color' ? Math.min(1, Math.max(0, c)) : Math.min(1e6, Math.max(-1e6, c)),
      );
      return d.type === 'vec3' && v.every((c) => c === 0) ? fallback : v;
    }
    default: {
      const n = typeof value === 'number' ? value : typeof value === 'boolean' ? Number(value) : NaN;
      if (!Number.isFinite(n)) return fallback;
      let x = Math.min(d.max, Math.max(d.min, n));
      if (d.choices) x = d.choices.reduce((best, c) => (Math.abs(c - x) < Math.abs(best - x) ? c : best), d.choices[0]);
      return d.type === 'int' ? Math.round(x) : x;
    }
  }
}

/**
 * Merges `partial` over `base` with every value checked: numbers clamped to their range (ints
 * rounded, choices snapped), unknown enum values and malformed vectors ignored, colours clamped
 * to 0..1. Unknown keys are ignored.
 */
export function normalizeOptions(
  partial: Partial<Record<keyof RenderOptions, unknown>> = {},
  base: Readonly<RenderOptions> = DEFAULT_RENDER_OPTIONS,
): RenderOptions {
  const out = { ...base } as Record<string, unknown>;
  for (const d of RENDER_OPTION_TABLE) {
    if (d.key in partial && partial[d.key] !== undefined) out[d.key] = clampValue(d, partial[d.key], base[d.key]);
  }
  const o = out as unknown as RenderOptions;
  const f = normalizeFeatures(featuresOf(o));
  o.reflectionBounces = f.reflectionBounces;
  o.aaSamples = f.aaSamples;
  o.maxStepsCap = f.maxStepsCap;
  return o;
}

/**
 * The code-choosing part of the options: the shader variant (normalized, so that options which draw
 * the same picture give the same variant). An effect is on when its strength is above 0, so a
 * strength slider recompiles only when it leaves or reaches 0.
 */
export function featuresOf(o: RenderOptions, lights?: readonly Light[]): ShaderFeatures {
  const lit = lightFeatures(o, lights);
  return normalizeFeatures({
    mode: o.mode,
    classic: o.classic,
    shadows: lit.shadows,
    ao: o.aoStrength > 0,
    sss: o.sssStrength > 0,
    glow: o.glowStrength > 0,
    fog: o.fogDensity > 0,
    dof: o.aperture > 0,
    coneEpsilon: o.coneEpsilon,
    bounds: o.bounds,
    reflectionBounces: o.reflectionBounces,
    aaSamples: o.aaSamples,
    countEvals: o.countEvals,
    maxStepsCap: o.maxStepsCap,
    lighting: o.lighting,
    sky: o.sky,
    lights: lit.lights,
  });
}

/**
 * True when two option sets, each with its scene's lights (undefined: the options' single light), need
 * different shader code (different variants).
 */
export function featuresDiffer(
  a: RenderOptions,
  b: RenderOptions,
  lightsA?: readonly Light[],
  lightsB?: readonly Light[],
): boolean {
  const fa = featuresOf(a, lightsA);
  const fb = featuresOf(b, lightsB);
  return (Object.keys(fa) as (keyof ShaderFeatures)[]).some((k) => fa[k] !== fb[k]);
}

/** The options featuresOf reads. */
export const CODE_OPTIONS = [
  'mode',
  'classic',
  'shadows',
  'aoStrength',
  'sssStrength',
  'glowStrength',
  'fogDensity',
  'aperture',
  'coneEpsilon',
  'bounds',
  'reflectionBounces',
  'aaSamples',
  'countEvals',
  'maxStepsCap',
  'lighting',
  'sky',
] as const satisfies readonly (keyof RenderOptions)[];

/** `next` with the code-choosing options of `prev` (for a variant that failed to compile). */
export function withCodeOptionsOf(next: RenderOptions, prev: RenderOptions): RenderOptions {
  const out = { ...next } as Record<string, unknown>;
  for (const k of CODE_OPTIONS) out[k] = prev[k];
  return out as unknown as RenderOptions;
}

/** Options saved in a document's `render` block (unknown keys are reported, not applied). */
export function optionsFromSettings(settings: RenderSettings | undefined): {
  options: Partial<RenderOptions>;
  unknownKeys: string[];
} {
  const options: Record<string, unknown> = {};
  const unknownKeys: string[] = [];
  for (const [k, v] of Object.entries(settings ?? {})) {
    if (Object.hasOwn(SPECS, k)) options[k] = v;
    else unknownKeys.push(k);
  }
  return { options: options as Partial<RenderOptions>, unknownKeys };
}

/** Uniform values (template uniform name -> value) for the options that are uniforms. */
export function optionUniforms(o: RenderOptions): Record<string, number | boolean | number[]> {
  const out: Record<string, number | boolean | number[]> = {};
  for (const d of RENDER_OPTION_TABLE) {
    if (!d.uniform) continue;
    const v = o[d.key];
    out[d.uniform] =
      d.type === 'enum' ? d.options.indexOf(v as string) : Array.isArray(v) ? [...v] : (v as number | boolean);
  }
  // Loop limits cannot exceed the compiled cap.
  out.sg_maxSteps = Math.min(o.maxSteps, o.maxStepsCap);
  out.sg_shadowSteps = Math.min(o.shadowSteps, o.maxStepsCap);
  return out;
}
