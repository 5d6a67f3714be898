import { MAX_LIGHTS, type Light } from '@sdfgraph/graph';
import type { RenderOptions } from './options.js';

/**
 * A scene's lights as the ray-march template reads them (`uniform vec4 sg_lights[8]`, two vec4 a
 * light: shaders/raymarch/uniforms.glsl), and the part of them that chooses code: how many lights
 * the shader loops over and whether it marches shadows at all. Colours, intensities, directions,
 * positions and softness are uniform values, so editing a light never recompiles.
 */

/** The lights a scene is lit by: its own, or (absent or empty) the render options' single light. */
export function sceneLights(o: RenderOptions, lights: readonly Light[] | undefined): readonly Light[] {
  if (lights && lights.length > 0) return lights.slice(0, MAX_LIGHTS);
  return [
    {
      type: 'directional',
      direction: o.lightDirection,
      color: o.lightColor,
      intensity: 1,
      shadows: o.shadows,
      softness: o.shadowSoftness,
    },
  ];
}

/**
 * The code-choosing part of the lights: their count, and shadows on when the shadows option is on
 * and some light casts one (a light without shadows then skips the march by its softness 0).
 */
export function lightFeatures(
  o: RenderOptions,
  lights: readonly Light[] | undefined,
): { lights: number; shadows: boolean } {
  const all = sceneLights(o, lights);
  return { lights: all.length, shadows: o.shadows && all.some((l) => l.shadows) };
}

/** `sg_lights`: per light (direction or position, 0 or 1) and (colour times intensity, softness or 0). */
export function lightUniforms(o: RenderOptions, lights: readonly Light[] | undefined): Float32Array {
  const out = new Float32Array(8 * MAX_LIGHTS);
  // Unused slots point up with no colour: a shader still looping over more lights than the scene now
  // has (its recompile under way) adds nothing there, where a zero direction would normalize to NaN.
  for (let i = 0; i < MAX_LIGHTS; i++) out[8 * i + 1] = 1;
  sceneLights(o, lights).forEach((l, i) => {
    const at = l.type === 'point' ? l.position : l.direction;
    out.set([at[0], at[1], at[2], l.type === 'point' ? 1 : 0], 8 * i);
    const c = l.color.map((x) => x * l.intensity);
    out.set([c[0], c[1], c[2], l.shadows ? l.softness : 0], 8 * i + 4);
  });
  return out;
}
