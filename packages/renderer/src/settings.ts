/**
 * The renderer's options, the uniforms a document's view implies and the headless-render protocol,
 * without three.js or any browser code: the entry `@sdfgraph/renderer/settings` for command-line
 * tools, which must start quickly (the package's main entry loads three.js).
 */
export {
  RENDER_OPTION_TABLE,
  DEFAULT_RENDER_OPTIONS,
  RENDER_MODES,
  normalizeOptions,
  type RenderOptions,
  type RenderMode,
  type OptionDescription,
} from './options.js';
export { documentUniforms, documentFeatures } from './frameUniforms.js';
export { MAX_SAMPLES, type RenderRequest, type RenderResponse, type TimingResponse } from './headless/protocol.js';
