import type { Diagnostic, SceneDocument } from '@sdfgraph/graph';
import type { GroundPlane } from './plan/ground.js';

/** What the compiler can produce. */
export type Target = 'webgl2' | 'webgl1' | 'snippet' | 'shadertoy';

/** What the ray-march shader outputs per pixel (paper 3.3.2). */
export type RenderMode = 'color' | 'depth' | 'steps' | 'normals' | 'quality';
/** Every render mode, in the order of the template's SG_MODE values (0 colour .. 4 quality). */
export const RENDER_MODES = ['color', 'depth', 'steps', 'normals', 'quality'] as const satisfies readonly RenderMode[];

/**
 * Renderer options that choose shader code: each is a compile-time constant of the assembled
 * shader's variant, and the variant holds only the code they select (everything else is a uniform).
 * Changing one of these means one recompile of the assembled shader, never of the graph. An effect
 * is on when its strength is above 0; a variant with it off has none of its code.
 */
export interface ShaderFeatures {
  /** Output: colour, depth, march steps, normals or distance quality. Only colour shades. */
  mode: RenderMode;
  /** The paper's march, normals, AO and shadows exactly, instead of the fast ones. */
  classic: boolean;
  /** Soft shadows (paper 3.5.6). */
  shadows: boolean;
  /** Ambient occlusion (paper 3.5.4). */
  ao: boolean;
  /** Subsurface scattering (paper 3.5.5). */
  sss: boolean;
  /** Glow from near misses of the camera ray. */
  glow: boolean;
  /** Fog (paper 3.5.3). */
  fog: boolean;
  /** Depth of field: a thin lens instead of a pinhole. */
  dof: boolean;
  /** Hit epsilon grows with the pixel footprint (fast march only). */
  coneEpsilon: boolean;
  /** March only inside the scene's bounding sphere (paper 3.3.3); auto = when the scene is bounded. */
  bounds: 'auto' | 'on' | 'off';
  /** Mirror reflection bounces, 0..3 (paper 3.5.2). */
  reflectionBounces: number;
  /** Samples per pixel for supersampling: 1, 4 or 9. */
  aaSamples: number;
  /** Count distance evaluations per pixel (for the benchmark); output goes to the colour channels. */
  countEvals: boolean;
  /** Hard cap on march steps; the loop bound is this compile-time constant. */
  maxStepsCap: number;
  /** The lighting model: the paper's Phong (equation 1) or physically based (GGX / Cook-Torrance). */
  lighting: 'classic' | 'pbr';
  /** A gradient sky as background, lighting the scene's ambient term. */
  sky: boolean;
  /** How many lights the shader loops over, 1..4 (their values are uniforms). */
  lights: number;
}

/** The renderer's default options as features (shaders/raymarch/uniforms.glsl: AO 3, fog 0.05, no SSS, glow or lens). */
export const DEFAULT_FEATURES: ShaderFeatures = {
  mode: 'color',
  classic: false,
  shadows: true,
  ao: true,
  sss: false,
  glow: false,
  fog: true,
  dof: false,
  coneEpsilon: false,
  bounds: 'auto',
  reflectionBounces: 1,
  aaSamples: 1,
  countEvals: false,
  maxStepsCap: 1024,
  lighting: 'classic',
  sky: false,
  lights: 1,
};

/** How unions are culled (plan/cullPlan.ts; the default is what sdfgraph ships; the others are for the benchmark). */
export interface CullStyle {
  /** No culling bounds at all: every child is evaluated (the paper's plain union). */
  enabled: boolean;
  /** nearest: visit children nearest bound first; fixed: in their order, each behind its own test. */
  order: 'nearest' | 'fixed';
  /** Children per group. */
  fanout: number;
  /** Children per lowest-level group (then `fanout` per level above). */
  leafGroup: number;
  /** Children at least this costly get their own bounding-sphere test. */
  leafCost: number;
  /** Groups bounded by rounded boxes (else spheres). */
  boxes: boolean;
  /**
   * Lazy: in the outer unions, a group far enough away (by sg_lazy and sg_lazyFloor, which the
   * ray-march template sets for marching and shadows) counts as its bound's distance (see emitGlsl).
   */
  lazy: boolean;
}

export const DEFAULT_CULL_STYLE: CullStyle = {
  enabled: true,
  order: 'nearest',
  fanout: 4,
  leafGroup: 4,
  leafCost: 4,
  boxes: true,
  lazy: true,
};

export interface CompileOptions {
  target?: Target;
  /** Inline param values as constants instead of uniforms. */
  bake?: boolean;
  /** Features for the full-shader targets (webgl1, webgl2, shadertoy). */
  features?: Partial<ShaderFeatures>;
  /**
   * Template uniform values the shadertoy target bakes as constants (e.g. the renderer's
   * `documentUniforms(doc)`: options and camera). Without them it uses the document's camera and the
   * template's defaults.
   */
  templateUniforms?: Record<string, number | boolean | readonly number[]>;
  /** How unions are culled; the default is best measured (bench/RESULTS.md), the rest are for comparison. */
  culling?: Partial<CullStyle>;
}

/** Where one param lives in the `sg_P` uniform array. */
export interface UniformSlot {
  nodeId: string;
  param: string;
  type: 'float' | 'int' | 'bool' | 'enum' | 'vec3' | 'color';
  /** Index into `uniform vec4 sg_P[...]`. */
  index: number;
  /** First component used (vec3 params start at 0 and take x, y, z). */
  component: number;
  /** Set for a node inside a definition's graph: that definition's id (`nodeId` names a node of its graph). */
  definition?: string;
}

/** Uniform values for one moment: the renderer uploads these; computing them never recompiles. */
export interface PackedUniforms {
  /** `sg_P` contents, 4 floats per vec4. */
  params: Float32Array;
  /** `sg_B` contents: culling spheres (centre xyz, radius w) for subtrees, in their own frames. */
  bounds: Float32Array;
  /** The scene's bounding sphere in world space, or null when the scene is unbounded. */
  sceneBound: [number, number, number, number] | null;
  /** 1 / Lipschitz bound of the scene: the largest safe fraction of the distance to step. */
  stepFactor: number;
  /**
   * A sphere (centre xyz, radius w) around every part whose distance is only a bound (Lipschitz > 1).
   * From a point whose distance d is at most its distance to this sphere, a full step of d is safe,
   * so only marches near those parts pay `stepFactor`. Radius -1e10: no such part; 1e10 (or absent):
   * unknown, `stepFactor` applies everywhere.
   */
  slowBound?: [number, number, number, number];
}

/** A full shader assembled for a target and feature set. */
export interface AssembledShader {
  code: string;
  /** Line number (1-based) in `code` where `sceneCode` line 1 starts, to map driver errors to nodes. */
  sceneLineOffset: number;
}

/** The result of compiling a graph. */
export interface CompileResult {
  ok: boolean;
  diagnostics: Diagnostic[];
  target: Target;
  /** The text for the requested target. Empty when !ok. */
  code: string;
  /**
   * The scene part, valid in GLSL ES 1.00 and 3.00: `uniform vec4 sg_P[]`, `uniform vec4 sg_B[]`,
   * `uniform float sg_time`, the library functions used, `float sdScene(vec3 p)` and
   * `SgMaterial sceneMaterial(vec3 p)` (colour, reflectivity, roughness, metalness, emission). With bake, values are literals.
   */
  sceneCode: string;
  /** Node id (or null) for each line of `sceneCode` (index 0 = line 1). */
  lineMap: (string | null)[];
  /**
   * For each line of `sceneCode`: the definition whose function it belongs to (its `lineMap` entry is then a
   * node of that definition's graph, or null in GLSL code), or null for the scene's own lines. Absent on
   * hand-made results.
   */
  lineDefinitions?: (string | null)[];
  slots: UniformSlot[];
  /** Sizes of the uniform arrays (each at least 1). */
  paramVec4Count: number;
  boundVec4Count: number;
  /** False when the scene contains an unbounded part (plane, infinite repetition). */
  bounded: boolean;
  /** True when some value depends on time; the renderer re-packs uniforms each frame. */
  usesTime: boolean;
  /** Library functions emitted, in order. */
  libraryFunctions: string[];
  /** Builds a full fragment shader around `sceneCode` (`templateUniforms` as in CompileOptions, shadertoy only). */
  assemble(
    target: 'webgl1' | 'webgl2' | 'shadertoy',
    features?: Partial<ShaderFeatures>,
    templateUniforms?: CompileOptions['templateUniforms'],
  ): AssembledShader;
  /** Computes every uniform for the given document values and time (params may change; structure may not). */
  packUniforms(doc: SceneDocument, time: number): PackedUniforms;
  /**
   * The ground plane split off from the scene (ground.ts) with the document's values at `time`, or
   * null when there is none; the viewport keeps its camera above it. Absent on hand-made results.
   */
  groundPlane?(doc: SceneDocument, time: number): GroundPlane | null;
}
