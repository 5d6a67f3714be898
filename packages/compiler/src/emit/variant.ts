import { RENDER_MODES, type ShaderFeatures } from '../types.js';
import type { MacroValues } from './conditionals.js';

/**
 * A shader variant: the features that choose template code, turned into the macros the template's
 * conditionals read (shaders/raymarch/README.md lists them) and the template files it is made of.
 */

/** The allowed `aaSamples` values (a square grid per pixel). */
export const AA_SAMPLES = [1, 4, 9] as const;

/**
 * Clamps features to what the template supports (bounces 0..3, aa 1/4/9, step cap 1..4096, a known
 * mode) and turns off what the variant cannot use, so that equal pictures get equal variants: outside
 * colour mode nothing is shaded (no shadows, AO, subsurface, glow or fog); the classic march has no cone.
 */
export function normalizeFeatures(f: ShaderFeatures): ShaderFeatures {
  const int = (v: number, lo: number, hi: number, dflt: number) =>
    Number.isFinite(v) ? Math.min(hi, Math.max(lo, Math.round(v))) : dflt;
  const aa = AA_SAMPLES.reduce(
    (best, s) => (Math.abs(s - f.aaSamples) < Math.abs(best - f.aaSamples) ? s : best),
    1 as number,
  );
  const mode = RENDER_MODES.includes(f.mode) ? f.mode : 'color';
  const shades = mode === 'color';
  return {
    mode,
    classic: !!f.classic,
    shadows: shades && !!f.shadows,
    ao: shades && !!f.ao,
    sss: shades && !!f.sss,
    glow: shades && !!f.glow,
    fog: shades && !!f.fog,
    dof: !!f.dof,
    coneEpsilon: !f.classic && !!f.coneEpsilon,
    bounds: f.bounds === 'on' || f.bounds === 'off' ? f.bounds : 'auto',
    reflectionBounces: int(f.reflectionBounces, 0, 3, 1),
    aaSamples: Number.isFinite(f.aaSamples) ? aa : 1,
    countEvals: !!f.countEvals,
    maxStepsCap: int(f.maxStepsCap, 1, 4096, 1024),
    lighting: f.lighting === 'pbr' ? 'pbr' : 'classic',
    sky: shades && !!f.sky,
    lights: shades ? int(f.lights, 1, 4, 1) : 1,
  };
}

/** What the variant needs to know about the scene and the target. */
export interface VariantScene {
  /** The scene has a bound (with a ground split: its objects have). */
  bounded: boolean;
  /** A ground plane is split off (the scene defines SG_GROUND); undefined: unknown, left to the GLSL preprocessor. */
  ground?: boolean;
  target: 'webgl1' | 'webgl2' | 'shadertoy';
}

/** Whether the march keeps to the scene's bounding sphere: `auto` means when the scene is bounded. */
export function usesBounds(f: ShaderFeatures, bounded: boolean): boolean {
  return f.bounds === 'on' || (f.bounds === 'auto' && bounded);
}

/** The macros the template's conditionals read, for normalized features `f`. */
export function variantMacros(f: ShaderFeatures, scene: VariantScene): MacroValues {
  const flag = (on: boolean) => (on ? 1 : 0);
  const macros = new Map<string, number | null>([
    ['SG_MODE', RENDER_MODES.indexOf(f.mode)],
    ['SG_CLASSIC', flag(f.classic)],
    ['SG_SHADOWS', flag(f.shadows)],
    ['SG_AO', flag(f.ao)],
    ['SG_SSS', flag(f.sss)],
    ['SG_GLOW', flag(f.glow)],
    ['SG_FOG', flag(f.fog)],
    ['SG_DOF', flag(f.dof)],
    ['SG_CONE', flag(f.coneEpsilon)],
    ['SG_BOUNDS', flag(usesBounds(f, scene.bounded))],
    ['SG_REFLECTION_BOUNCES', f.reflectionBounces],
    ['SG_AA_GRID', Math.round(Math.sqrt(f.aaSamples))],
    ['SG_MAX_STEPS_CAP', f.maxStepsCap],
    ['SG_COUNT_EVALS', f.countEvals ? 1 : null],
    ['SG_PBR', flag(f.lighting === 'pbr')],
    ['SG_SKY', flag(f.sky)],
    ['SG_LIGHTS', f.lights],
    ['SG_SHADERTOY', scene.target === 'shadertoy' ? 1 : null],
  ]);
  if (scene.ground !== undefined) macros.set('SG_GROUND', scene.ground ? 1 : null);
  return macros;
}

/** The template files after the scene, in splice order: the classic or the fast march and shading. */
export function templateParts(f: ShaderFeatures): string[] {
  return f.classic
    ? ['common', 'march', 'marchClassic', 'shadeClassic', 'shade', 'main']
    : ['common', 'march', 'marchFast', 'shadeFast', 'shade', 'main'];
}

/** One line naming the variant, for the shader's header. */
export function describeVariant(f: ShaderFeatures, scene: VariantScene): string {
  const effects = (['shadows', 'ao', 'sss', 'glow', 'fog', 'dof', 'coneEpsilon'] as const).filter((k) => f[k]);
  return [
    `mode ${f.mode}`,
    f.classic ? 'classic march' : 'fast march',
    `effects ${effects.length ? effects.join(' ') : 'none'}`,
    `bounds ${usesBounds(f, scene.bounded) ? 'on' : 'off'}`,
    `reflectionBounces ${f.reflectionBounces}`,
    `aaSamples ${f.aaSamples}`,
    `countEvals ${f.countEvals}`,
    `maxStepsCap ${f.maxStepsCap}`,
    `lighting ${f.lighting}${f.sky ? ' sky' : ''}, lights ${f.lights}`,
  ].join(', ');
}
