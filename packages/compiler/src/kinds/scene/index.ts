import type { KindDef } from '../types.js';
import { materialKind } from './material.js';
import { output } from './output.js';

/** The kinds that make a scene of shapes: a material on a shape, and the output the scene is. */
export const sceneKinds: KindDef[] = [materialKind, output];
