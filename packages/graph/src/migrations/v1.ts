import type { Migration } from '../migrate.js';
import { addLookDefaults } from './v1Look.js';

/**
 * The steps of the v1 -> v2 migration (format version 2: definitions, lights, materials, animation). Each
 * step is a pure function of the whole document and leaves a v1 file meaning what it meant. Version 2's
 * new top-level fields are all optional, so definitions need no step; helpers that add fields with
 * defaults (the "look" helper's material and lighting defaults) append their own step to this list.
 * `migrateDocument` sets the version number itself.
 */
export const V1_TO_V2_STEPS: readonly Migration[] = [addLookDefaults];

/** Turns a version 1 document into version 2 by running `V1_TO_V2_STEPS` in order. */
export const migrateV1: Migration = (doc) => V1_TO_V2_STEPS.reduce((current, step) => step(current), doc);
