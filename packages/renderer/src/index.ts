export { RaymarchRenderer, type RendererInit, type FrameStats, type RendererEvents } from './RaymarchRenderer.js';
export {
  RENDER_OPTION_TABLE,
  DEFAULT_RENDER_OPTIONS,
  RENDER_MODES,
  normalizeOptions,
  optionsFromSettings,
  optionUniforms,
  featuresOf,
  featuresDiffer,
  type RenderOptions,
  type RenderMode,
  type OptionDescription,
  type OptionGroup,
} from './options.js';
export {
  DEFAULT_CAMERA,
  normalizeCamera,
  cameraFromDocument,
  cameraRay,
  cameraBasis,
  type CameraState,
} from './camera.js';
export {
  orbitTurntable,
  dollyTurntable,
  panTurntable,
  keepAboveGround,
  groundMargin,
  heightAbove,
  MAX_PITCH,
  WORLD_UP,
} from './turntable.js';
export type { ControlsKind } from './controls.js';
export type { GroundPlane } from '@sdfgraph/compiler';
export { mapShaderLog, type ShaderProblem, type ShaderErrorReport } from './shaderErrors.js';
export { frameUniforms, boundsActive, documentUniforms, documentFeatures } from './frameUniforms.js';
export { FrameCost, GUARD_SCALE } from './adaptive.js';
export type { RenderFramesOptions } from './RaymarchRenderer.js';
export type { PickResult } from './picking.js';
export type { Pixels, UniformValues } from './backend/types.js';
export { sceneCodeResult, type SceneCodeInput } from './sceneCodeResult.js';
export type { RenderRequest, RenderResponse, TimingResponse } from './headless/protocol.js';
export {
  createGpuSampler,
  gpuFieldInput,
  GpuSamplerError,
  type GpuFieldInput,
  type GpuFieldSampler,
  type GpuSamplerOptions,
} from './mesh/index.js';
export { sceneLights, lightFeatures, lightUniforms } from './lights.js';
