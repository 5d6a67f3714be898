export * from './types.js';
export { compileGraph, compileProgram, type CompiledProgram } from './compile.js';
export type { GroundPlane } from './plan/ground.js';
export { createEvaluator, type SceneEvaluator } from './evaluator.js';
export {
  findHiddenResults,
  type HiddenResult,
  type HiddenResultKind,
  type HiddenResultOptions,
} from './hiddenResults.js';
export { createSceneField, type SceneField, type SceneFieldOptions, type Material } from './field.js';
export { KINDS, CATALOG, getKind, signatureOf, outputType } from './kinds/registry.js';
export { CATEGORIES, type KindDef, type Category, type Bound, type Sphere } from './kinds/types.js';
export { glslFloat } from './emit/format.js';
export { kindsMarkdown } from './docs.js';
export { sampleDocument, type SampleVariant } from './sample.js';
export {
  assembleShader,
  parseTemplateUniforms,
  shadertoySceneInputs,
  TEMPLATE_UNIFORMS,
  type AssembleInfo,
  type TemplateUniform,
  type TemplateUniformType,
  type ShadertoyValues,
} from './emit/assemble.js';
export { normalizeFeatures, usesBounds, AA_SAMPLES } from './emit/variant.js';
