import { RAYMARCH } from '../generated/shaderSources.js';
import type { AssembledShader, ShaderFeatures } from '../types.js';
import { resolveConditionals } from './conditionals.js';
import { glslFloat } from './format.js';
import { namesIn, pruneTemplate } from './prune.js';
import { describeVariant, normalizeFeatures, templateParts, variantMacros, type VariantScene } from './variant.js';

/**
 * Splices a compiled scene into the ray-march template (shaders/raymarch/) for one target and one
 * variant: the features choose the template's code (variant.ts), the other options are uniforms
 * (declared in shaders/raymarch/uniforms.glsl). The shadertoy target turns every uniform into a constant.
 */

/** The GLSL type of a template uniform. */
export type TemplateUniformType = 'float' | 'int' | 'bool' | 'vec2' | 'vec3' | 'vec4';

/** One uniform of the ray-march template, read from shaders/raymarch/uniforms.glsl. */
export interface TemplateUniform {
  name: string;
  type: TemplateUniformType;
  /** Default value (components, of every element of an array); bools are 0 or 1. Empty when `shadertoy` is set. */
  value: number[];
  /** Elements of a uniform array (`uniform vec4 sg_lights[8];`); absent for a single value. */
  count?: number;
  /** A shadertoy expression used instead of a constant (e.g. `iResolution.xy`). */
  shadertoy?: string;
  /** The description after `|` in the declaration. */
  doc: string;
}

/** Values for the shadertoy target, which has no uniforms (the scene's own inputs: shadertoySceneInputs). */
export interface ShadertoyValues {
  sceneBound: number[] | null;
  stepFactor: number;
  /** See PackedUniforms.slowBound; absent = everywhere. */
  slowBound?: readonly number[];
  /** Template uniforms to bake instead of their defaults, e.g. `{ sg_eye: [0, 2, 5], sg_fogDensity: 0.1 }`. */
  uniforms?: Record<string, number | boolean | readonly number[]>;
}

const COMPONENTS: Record<TemplateUniformType, number> = { float: 1, int: 1, bool: 1, vec2: 2, vec3: 3, vec4: 4 };
const DECLARATION = /^uniform (float|int|bool|vec2|vec3|vec4) (sg_\w+)(?:\[(\d+)\])?; \/\/ (.*?) \| (.*)$/;

/** Parses the template's uniform declarations (one a line, `uniform T NAME; // DEFAULT | doc`). */
export function parseTemplateUniforms(source: string): TemplateUniform[] {
  const out: TemplateUniform[] = [];
  for (const line of source.split('\n')) {
    if (!line.startsWith('uniform ')) continue;
    const m = DECLARATION.exec(line);
    if (!m) throw new Error(`shaders/raymarch/uniforms.glsl: cannot read "${line}"`);
    const [, type, name, size, def, doc] = m as unknown as [
      string,
      TemplateUniformType,
      string,
      string,
      string,
      string,
    ];
    const count = size === undefined ? undefined : Number(size);
    if (def.startsWith('@')) {
      out.push({ name, type, value: [], shadertoy: def.slice(1), doc });
      continue;
    }
    const value = def.split(',').map((s) => (s.trim() === 'true' ? 1 : s.trim() === 'false' ? 0 : Number(s)));
    if (value.length !== COMPONENTS[type] * (count ?? 1) || value.some((v) => !Number.isFinite(v))) {
      throw new Error(`shaders/raymarch/uniforms.glsl: bad default for ${name}: "${def}"`);
    }
    out.push(count === undefined ? { name, type, value, doc } : { name, type, value, count, doc });
  }
  return out;
}

/** Every uniform the template declares, with its default: the single table the renderer's options read. */
export const TEMPLATE_UNIFORMS: readonly TemplateUniform[] = parseTemplateUniforms(RAYMARCH.uniforms ?? '');

/** What assembleShader needs to know about the scene besides its code. */
export interface AssembleInfo {
  paramVec4Count: number;
  boundVec4Count: number;
  bounded: boolean;
  /** A ground plane is split off (`#define SG_GROUND` in the scene); undefined: not known. */
  ground?: boolean;
}

/**
 * Builds a full fragment shader: target header, template uniforms, the scene, then the template
 * parts of the variant (helpers, march, shading, per-pixel entry) with the branches of other
 * variants left out. `sceneLineOffset` is the 1-based line of `code` on which `sceneCode` line 1
 * sits, so a driver error at line L maps to `lineMap[L - sceneLineOffset]`. For shadertoy the scene
 * declares no uniforms: its inputs are constants (shadertoySceneInputs), as compileGraph emits them.
 *
 * @example
 * const { code } = assembleShader(result.sceneCode, result, 'webgl2', DEFAULT_FEATURES);
 */
export function assembleShader(
  sceneCode: string,
  info: AssembleInfo,
  target: 'webgl1' | 'webgl2' | 'shadertoy',
  features: ShaderFeatures,
  shadertoyValues?: ShadertoyValues,
): AssembledShader {
  const f = normalizeFeatures(features);
  const variant: VariantScene = { bounded: info.bounded, ground: info.ground, target };
  const isToy = target === 'shadertoy';
  const resolved = resolveConditionals(
    templateParts(f)
      .map((n) => template(n))
      .join('\n'),
    variantMacros(f, variant),
  );
  const after = pruneTemplate(resolved, [isToy ? 'mainImage' : 'main']);
  const zero = isToy
    ? '#define SG_ZERO min(iFrame, 0)'
    : target === 'webgl2'
      ? '#define SG_ZERO int(min(sg_frame, 0.0))'
      : '#define SG_ZERO 0';
  // Only the uniforms the variant's code reads are declared (the renderer skips the others).
  const read = new Set([...after.names, ...namesIn(zero)]);
  const uniforms = TEMPLATE_UNIFORMS.filter((u) => read.has(u.name));
  const uniformBlock = isToy ? shadertoyConstants(uniforms, shadertoyValues) : uniformDeclarations(uniforms);
  const before =
    [header(target, f, variant), uniformBlock, zero, '// ---- Scene (generated by the sdfgraph compiler) ----'].join(
      '\n',
    ) + '\n';
  const sceneText = sceneCode.endsWith('\n') ? sceneCode : sceneCode + '\n';
  const templateText = "// ---- Ray-march template (shaders/raymarch/, this variant's part) ----\n" + after.code + '\n';
  return { code: before + sceneText + templateText, sceneLineOffset: lineCount(before) + 1 };
}

function uniformDeclarations(uniforms: readonly TemplateUniform[]): string {
  return [
    '// Renderer options (shaders/raymarch/uniforms.glsl says what each does).',
    ...uniforms.map((u) => `uniform ${u.type} ${u.name}${u.count === undefined ? '' : `[${u.count}]`};`),
  ].join('\n');
}

function template(name: string): string {
  const text = RAYMARCH[name];
  if (text === undefined) throw new Error(`missing shaders/raymarch/${name}.glsl (run node scripts/embedShaders.mjs)`);
  return text.endsWith('\n') ? text.slice(0, -1) : text;
}

function lineCount(text: string): number {
  let n = 0;
  for (let i = 0; i < text.length; i++) if (text.charCodeAt(i) === 10) n++;
  return n;
}

function header(target: 'webgl1' | 'webgl2' | 'shadertoy', f: ShaderFeatures, variant: VariantScene): string {
  const defines = [
    `#define SG_MAX_STEPS_CAP ${f.maxStepsCap}`,
    `#define SG_REFLECTION_BOUNCES ${f.reflectionBounces}`,
    `#define SG_AA_GRID ${Math.round(Math.sqrt(f.aaSamples))}`,
    `#define SG_LIGHTS ${f.lights}`,
    ...(f.countEvals ? ['#define SG_COUNT_EVALS'] : []),
  ];
  const note = `// sdfgraph ray-march shader (${target}): ${describeVariant(f, variant)}.`;
  if (target === 'webgl2') {
    return [
      '#version 300 es',
      note,
      'precision highp float;',
      'precision highp int;',
      ...defines,
      'out vec4 sg_fragColor;',
      '#define SG_FRAG_COLOR sg_fragColor',
    ].join('\n');
  }
  if (target === 'webgl1') {
    return [
      '#version 100',
      note,
      '#ifdef GL_FRAGMENT_PRECISION_HIGH',
      'precision highp float;',
      'precision highp int;',
      '#else',
      'precision mediump float;',
      'precision mediump int;',
      '#endif',
      ...defines,
      '#define SG_FRAG_COLOR gl_FragColor',
    ].join('\n');
  }
  return [
    note,
    '// Paste into shadertoy.com as the Image shader. Camera and options are the constants below.',
    '#define SG_SHADERTOY',
    ...defines,
  ].join('\n');
}

/** A GLSL literal of the given type from components. */
function literal(type: TemplateUniformType, v: readonly number[]): string {
  if (type === 'bool') return v[0] ? 'true' : 'false';
  if (type === 'int') return String(Math.round(v[0] ?? 0));
  if (type === 'float') return glslFloat(v[0] ?? 0);
  return `${type}(${Array.from({ length: COMPONENTS[type] }, (_, i) => glslFloat(v[i] ?? 0)).join(', ')})`;
}

function shadertoyConstants(uniforms: readonly TemplateUniform[], values: ShadertoyValues | undefined): string {
  const given: Record<string, number | boolean | readonly number[]> = {
    sg_stepFactor: values?.stepFactor ?? 1,
    sg_slowBound: values?.slowBound ?? [0, 0, 0, 1e10],
    sg_sceneBound: values?.sceneBound ?? [0, 0, 0, 0],
    ...values?.uniforms,
  };
  const lines = ['// Renderer options as constants (see shaders/raymarch/uniforms.glsl for what each does).'];
  for (const u of uniforms) {
    if (u.shadertoy !== undefined) {
      lines.push(`#define ${u.name} ${u.shadertoy}`);
      continue;
    }
    const g = given[u.name];
    const v = g === undefined ? u.value : typeof g === 'boolean' ? [g ? 1 : 0] : typeof g === 'number' ? [g] : g;
    if (u.count === undefined) lines.push(`const ${u.type} ${u.name} = ${literal(u.type, v)};`);
    else {
      const size = COMPONENTS[u.type];
      const items = Array.from({ length: u.count }, (_, i) =>
        literal(u.type, Array.from(v).slice(i * size, i * size + size)),
      );
      lines.push(`const ${u.type} ${u.name}[${u.count}] = ${u.type}[${u.count}](${items.join(', ')});`);
    }
  }
  return lines.join('\n');
}

/**
 * The scene's inputs for the shadertoy target, which has no uniforms: `sg_P` and `sg_B` as constant
 * arrays of the given values and `sg_time` as iTime, one line each where the other targets declare
 * the three uniforms (so that the scene's lineMap holds for both).
 */
export function shadertoySceneInputs(
  paramVec4Count: number,
  boundVec4Count: number,
  params: Float32Array,
  bounds: Float32Array,
): [string, string, string] {
  const array = (name: string, n: number, data: Float32Array) =>
    `const vec4 ${name}[${n}] = vec4[${n}](${Array.from({ length: n }, (_, i) => literal('vec4', Array.from(data.subarray(i * 4, i * 4 + 4)))).join(', ')});`;
  return [array('sg_P', paramVec4Count, params), array('sg_B', boundVec4Count, bounds), '#define sg_time iTime'];
}
