/**
 * @sdfgraph/glsl: the user-written GLSL of custom nodes. `checkCustomFunction` accepts the safe subset of GLSL
 * ES 3.00 (one function `float f(vec3 p)`), `printCustomFunction` writes it into a scene shader, and
 * `compileCustomCpu` interprets the same tree on the CPU.
 */
export { checkCustomFunction, MAX_STEPS } from './check/checkFunction.js';
export { MAX_ITERATIONS } from './check/checkFor.js';
export { MAX_CODE_LENGTH } from './check/syntax.js';
export { printCustomFunction, type PrintOptions } from './print.js';
export { compileCustomCpu, type CustomCpuFunction, type CpuOptions, type Vec3 } from './cpu/compile.js';
export type * from './types.js';
