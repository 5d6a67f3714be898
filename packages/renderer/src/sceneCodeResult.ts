import { assembleShader, DEFAULT_FEATURES, type CompileResult, type PackedUniforms } from '@sdfgraph/compiler';

/** A hand-written scene: sceneCode in the CompileResult contract plus its uniform values. */
export interface SceneCodeInput {
  sceneCode: string;
  paramVec4Count: number;
  boundVec4Count: number;
  bounded: boolean;
  /** Uniform values (defaults: zeros, no scene bound, step factor 1); plain arrays are accepted. */
  packed?: {
    params?: ArrayLike<number>;
    bounds?: ArrayLike<number>;
    sceneBound?: PackedUniforms['sceneBound'];
    stepFactor?: number;
    slowBound?: PackedUniforms['slowBound'];
  };
  usesTime?: boolean;
}

/**
 * Wraps hand-written scene code as a CompileResult so the renderer (and the template tests) can run
 * it without a graph. lineMap maps every line to null. Its shadertoy shader keeps the code's own
 * declarations (shadertoy has no uniforms, so a scene for it must declare its inputs as constants,
 * as shadertoySceneInputs writes them).
 */
export function sceneCodeResult(input: SceneCodeInput): CompileResult {
  const packed: PackedUniforms = {
    params: sized(input.packed?.params, input.paramVec4Count),
    bounds: sized(input.packed?.bounds, input.boundVec4Count),
    sceneBound: input.packed?.sceneBound ?? null,
    stepFactor: input.packed?.stepFactor ?? 1,
    ...(input.packed?.slowBound ? { slowBound: input.packed.slowBound } : {}),
  };
  const info = { paramVec4Count: input.paramVec4Count, boundVec4Count: input.boundVec4Count, bounded: input.bounded };
  return {
    ok: true,
    diagnostics: [],
    target: 'webgl2',
    code: '',
    sceneCode: input.sceneCode,
    lineMap: input.sceneCode.split('\n').map(() => null),
    slots: [],
    ...info,
    usesTime: !!input.usesTime,
    libraryFunctions: [],
    assemble: (target, features) =>
      assembleShader(
        input.sceneCode,
        info,
        target,
        { ...DEFAULT_FEATURES, ...features },
        target === 'shadertoy' ? packed : undefined,
      ),
    packUniforms: () => packed,
  };
}

/** A Float32Array of exactly `vec4s` * 4 floats (missing values are 0). */
function sized(values: ArrayLike<number> | undefined, vec4s: number): Float32Array {
  const out = new Float32Array(Math.max(1, vec4s) * 4);
  if (values) out.set(Array.from(values).slice(0, out.length));
  return out;
}
