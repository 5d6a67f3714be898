import { CATALOG, compileGraph, type CompileResult } from '@sdfgraph/compiler';
import type { BenchMode } from './modes.js';
import type { SceneDocument } from '@sdfgraph/graph';
import type { SceneCodeInput } from '@sdfgraph/renderer';

/**
 * The scene code of `result` with a counter after every primitive (and fractal) evaluation in
 * `sdScene` (and, with a ground plane, in `sdObjects` and `sdGroundPlane`, which the march samples), for the scaling
 * benchmark: culling bounds change how many primitives one evaluation of
 * the scene runs, not how many evaluations a pixel needs. The template outputs this count instead
 * of sg_map's when the scene defines SG_COUNT_PRIMITIVES (shaders/raymarch/main.glsl).
 * Every emitted line is one statement, and the line map tags each primitive's line with its node.
 * `bounds` counts the culling-bound distances computed instead (emitGlsl writes each as
 * `float sg_c.. = length(...` or `sdBox(...` for a rounded box, or, for a lone test, `if (length(...`).
 */
export function countingScene(
  result: CompileResult,
  doc: SceneDocument,
  time = 0,
  what: 'primitives' | 'bounds' = 'primitives',
): SceneCodeInput {
  const kindOf = new Map(doc.nodes.map((n) => [n.id, n.kind]));
  const isLeaf = (id: string | null) => {
    const def = id ? CATALOG.get(kindOf.get(id) ?? '') : undefined;
    return def?.category === 'primitives' || def?.category === 'fractals';
  };
  const lines = result.sceneCode.split('\n');
  let inScene = false;
  const out = lines.map((line, i) => {
    if (/^float (sdScene|sdObjects|sdGroundPlane)\(/.test(line)) inScene = true;
    else if (inScene && line === '}') inScene = false;
    else if (inScene && what === 'primitives' && isLeaf(result.lineMap[i]) && /^\s*float sg_d\w* = .*;$/.test(line))
      return `${line} sg_primEvals += 1.0;`;
    else if (inScene && what === 'bounds' && /^\s*float sg_c\w* = (length|sdBox)\(/.test(line))
      return `${line} sg_primEvals += 1.0;`;
    else if (inScene && what === 'bounds' && /^\s*if \((length|sdBox)\(/.test(line))
      return `sg_primEvals += 1.0; ${line}`;
    return line;
  });
  const packed = result.packUniforms(doc, time);
  return {
    sceneCode: ['#define SG_COUNT_PRIMITIVES', 'float sg_primEvals = 0.0;', ...out].join('\n'),
    paramVec4Count: result.paramVec4Count,
    boundVec4Count: result.boundVec4Count,
    bounded: result.bounded,
    usesTime: result.usesTime,
    packed: {
      params: Array.from(packed.params),
      bounds: Array.from(packed.bounds),
      sceneBound: packed.sceneBound,
      stepFactor: packed.stepFactor,
      ...(packed.slowBound ? { slowBound: packed.slowBound } : {}),
    },
  };
}

/**
 * The scene of `result` as hand-written scene code with its uniform values, optionally with the
 * full scene-wide step factor everywhere (no slowBound shortcut): the reference render uses this so
 * that it does not rest on the fast march's own reasoning.
 */
export function plainScene(result: CompileResult, doc: SceneDocument, time = 0): SceneCodeInput {
  const packed = result.packUniforms(doc, time);
  return {
    sceneCode: result.sceneCode,
    paramVec4Count: result.paramVec4Count,
    boundVec4Count: result.boundVec4Count,
    bounded: result.bounded,
    usesTime: result.usesTime,
    packed: {
      params: Array.from(packed.params),
      bounds: Array.from(packed.bounds),
      sceneBound: packed.sceneBound,
      stepFactor: packed.stepFactor,
      slowBound: [0, 0, 0, 1e10],
    },
  };
}

/**
 * A baked compile (params as literals: the scaling scenes have more params than a fragment shader
 * may have uniforms) as scene code.
 */
export function bakedScene(baked: CompileResult, doc: SceneDocument): SceneCodeInput {
  const packed = baked.packUniforms(doc, 0);
  return {
    sceneCode: baked.sceneCode,
    paramVec4Count: baked.paramVec4Count,
    boundVec4Count: baked.boundVec4Count,
    bounded: baked.bounded,
    packed: {
      sceneBound: packed.sceneBound,
      stepFactor: packed.stepFactor,
      ...(packed.slowBound ? { slowBound: packed.slowBound } : {}),
    },
  };
}

/**
 * A scaling scene compiled baked for one mode: fast culls with the compiler's spheres, paper has none
 * (a plain union, inside the paper's one bounding sphere when bounds are on).
 */
export function compileScaling(doc: SceneDocument, mode: BenchMode): CompileResult {
  return compileGraph(doc, { bake: true, ...(mode === 'paper' ? { culling: { enabled: false } } : {}) });
}
