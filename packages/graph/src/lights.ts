import { z } from 'zod';
import { LIMITS } from './limits.js';

/**
 * A scene's lights (format version 2, `lights`): up to four directional and point lights, each with
 * its own colour, intensity and soft shadow. A document without `lights` is lit by the render
 * block's single light (`lightDirection`, `lightColor`, `shadows`, `shadowSoftness`), as version 1 was.
 */

/** The most lights a scene holds (the shader loops over at most this many). */
export const MAX_LIGHTS = 4;

const finite = z
  .number({ error: (iss) => (iss.input === undefined ? 'is missing' : 'must be a number') })
  .refine((n) => Number.isFinite(n) && Math.abs(n) <= LIMITS.maxAbsNumber, {
    message: `must be a finite number between -${LIMITS.maxAbsNumber} and ${LIMITS.maxAbsNumber}`,
  });
const vec3 = z.tuple([finite, finite, finite], { error: 'must be a list of three numbers [x, y, z]' });
const component = z
  .number({ error: 'must be a number from 0 to 1' })
  .min(0, 'must be a number from 0 to 1')
  .max(1, 'must be a number from 0 to 1');

/** The fields both light types share. */
const common = {
  color: z.tuple([component, component, component], { error: 'must be a colour [r, g, b], each from 0 to 1' }),
  intensity: finite.refine((n) => n >= 0 && n <= 100, { message: 'must be from 0 to 100' }),
  shadows: z.boolean({ error: 'must be true or false' }),
  /** Quilez's k: large is a hard shadow, small a wide penumbra. */
  softness: finite.refine((n) => n >= 1 && n <= 256, { message: 'must be from 1 to 256' }),
};

/** One light: `directional` shines along `direction` (towards the light), `point` from `position`. */
export const lightSchema = z.discriminatedUnion(
  'type',
  [
    z.strictObject({
      type: z.literal('directional'),
      direction: vec3.refine((v) => v.some((x) => x !== 0), {
        message: 'must not be [0, 0, 0]: a direction needs a length',
      }),
      ...common,
    }),
    z.strictObject({ type: z.literal('point'), position: vec3, ...common }),
  ],
  { error: 'must have a "type" of "directional" or "point"' },
);

/** The document's `lights` list. */
export const lightsSchema = z.array(lightSchema).max(MAX_LIGHTS, `may hold at most ${MAX_LIGHTS} lights`);

/** One light of a scene. */
export type Light = z.infer<typeof lightSchema>;

/** A light as the editor adds it: warm, from above and to the side, with a soft shadow. */
export function newLight(type: Light['type'], index: number): Light {
  const side = index % 2 === 0 ? 1 : -1;
  const shared = { color: [1, 0.95, 0.9] as [number, number, number], shadows: true, softness: 16 };
  return type === 'directional'
    ? { type, direction: [0.5 * side, 0.8, 0.33], intensity: 1, ...shared }
    : { type, position: [2 * side, 3, 2], intensity: 3, ...shared };
}
