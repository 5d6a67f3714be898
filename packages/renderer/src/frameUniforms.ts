import type { CompileResult, PackedUniforms, ShaderFeatures } from '@sdfgraph/compiler';
import type { Light, SceneDocument } from '@sdfgraph/graph';
import { lightUniforms } from './lights.js';
import type { UniformValues } from './backend/types.js';
import { cameraFromDocument, cameraUniforms, type CameraState } from './camera.js';
import { featuresOf, normalizeOptions, optionsFromSettings, optionUniforms, type RenderOptions } from './options.js';

/** Everything one frame's uniforms depend on. */
export interface FrameState {
  options: RenderOptions;
  camera: CameraState;
  packed: PackedUniforms;
  bounded: CompileResult['bounded'];
  width: number;
  height: number;
  frame: number;
  time: number;
  /** The scene's lights (SceneDocument.lights); absent: the options' single light. */
  lights?: readonly Light[];
}

/**
 * Whether the bounding-sphere march applies (paper 3.3.3): `auto` turns it on for bounded scenes. The
 * shader's variant decides it at compile time (usesBounds) and skips a scene bound of radius 0 (none).
 */
export function boundsActive(
  options: RenderOptions,
  bounded: boolean,
  sceneBound: PackedUniforms['sceneBound'],
): boolean {
  if (!sceneBound || options.bounds === 'off') return false;
  return options.bounds === 'on' || bounded;
}

/** All uniforms of the assembled shader for one frame: options, camera, frame, scene values. */
export function frameUniforms(s: FrameState): UniformValues {
  return {
    ...optionUniforms(s.options),
    ...cameraUniforms(s.camera),
    sg_resolution: [s.width, s.height],
    sg_frame: s.frame,
    sg_lights: lightUniforms(s.options, s.lights),
    sg_time: s.time,
    sg_P: s.packed.params,
    sg_B: s.options.classic ? withoutCulling(s.packed.bounds) : s.packed.bounds,
    sg_stepFactor: s.packed.stepFactor,
    sg_slowBound: s.packed.slowBound ?? [0, 0, 0, 1e10],
    sg_sceneBound: s.packed.sceneBound ?? [0, 0, 0, 0],
  };
}

/**
 * Classic mode uses one bounding sphere only (paper 3.3.3): the compiler's per-subtree culling
 * spheres get a huge radius, which makes every culling test pass (see packBounds).
 */
function withoutCulling(bounds: Float32Array): Float32Array {
  const out = new Float32Array(bounds);
  for (let i = 3; i < out.length; i += 4) out[i] = 1e10;
  return out;
}

/**
 * The template uniforms a document's own view implies (its `render` options and `camera`), for
 * baking into the shadertoy target:
 * `compileGraph(doc, { target: 'shadertoy', features: documentFeatures(doc), templateUniforms: documentUniforms(doc) })`.
 */
export function documentUniforms(
  doc: Pick<SceneDocument, 'render' | 'camera' | 'lights'>,
): Record<string, number | boolean | number[]> {
  const options = normalizeOptions(optionsFromSettings(doc.render).options);
  return {
    ...optionUniforms(options),
    ...cameraUniforms(cameraFromDocument(doc)),
    sg_lights: Array.from(lightUniforms(options, doc.lights)),
  };
}

/**
 * The shader variant a document's own `render` options choose, to go with documentUniforms in an
 * export: `compileGraph(doc, { target: 'shadertoy', features: documentFeatures(doc), templateUniforms: documentUniforms(doc) })`.
 */
export function documentFeatures(doc: Pick<SceneDocument, 'render' | 'lights'>): ShaderFeatures {
  return featuresOf(normalizeOptions(optionsFromSettings(doc.render).options), doc.lights);
}
