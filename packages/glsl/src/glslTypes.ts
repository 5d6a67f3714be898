import type { GlslType } from './types.js';

/**
 * Facts about the subset's types (GLSL ES 3.00 §4.1): component counts, vector and matrix sizes, and the
 * CPU representation of values (scalars are numbers, bool as 0 or 1; vectors and matrices are arrays,
 * matrices column-major as §5.4.2 lays them out).
 */

/** A CPU value: a number for float/int/bool, an array for vectors and matrices. */
export type Value = number | number[];

/** Types a local may be declared with, in the order messages list them. */
export const LOCAL_TYPES: readonly GlslType[] = ['float', 'int', 'bool', 'vec2', 'vec3', 'vec4', 'mat2', 'mat3'];

const COMPONENTS: Record<GlslType, number> = { float: 1, int: 1, bool: 1, vec2: 2, vec3: 3, vec4: 4, mat2: 4, mat3: 9 };

/** Number of scalar components of a type (a mat3 has 9). */
export const componentCount = (t: GlslType): number => COMPONENTS[t];

export const isScalar = (t: GlslType): boolean => t === 'float' || t === 'int' || t === 'bool';
export const isVector = (t: GlslType): boolean => t === 'vec2' || t === 'vec3' || t === 'vec4';
export const isMatrix = (t: GlslType): boolean => t === 'mat2' || t === 'mat3';
/** float or a float vector: GLSL's genType (§8). */
export const isGenType = (t: GlslType): boolean => t === 'float' || isVector(t);

/** The float vector of n components (1 gives float). */
export function vectorOf(n: number): GlslType {
  return (['float', 'float', 'vec2', 'vec3', 'vec4'] as const)[n]!;
}

/** Columns (= rows) of a matrix type. */
export const matrixSize = (t: GlslType): number => (t === 'mat2' ? 2 : 3);

/** True when the name is one of the subset's type keywords. */
export function isTypeName(name: string): name is GlslType {
  return (LOCAL_TYPES as readonly string[]).includes(name);
}
