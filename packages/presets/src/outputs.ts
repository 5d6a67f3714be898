import { createHash } from 'node:crypto';
import type { SceneDocument, Vec3 } from '@sdfgraph/graph';
import {
  compileGraph,
  createEvaluator,
  type CompileOptions,
  type CompileResult,
  type ShaderFeatures,
} from '@sdfgraph/compiler';
import { PRESETS } from './index.js';

/** One compiler output of one preset, named `<preset>.<target>[.<variant>]`. */
export interface PresetOutput {
  name: string;
  text: string;
}

/** Feature sets that together take every branch of the template's conditionals. */
export const OUTPUT_VARIANTS: readonly Partial<ShaderFeatures>[] = [
  {},
  { classic: true },
  { mode: 'depth' },
  { mode: 'steps', classic: true, countEvals: true },
  { mode: 'normals', classic: true },
  { mode: 'quality', bounds: 'off' },
  { sss: true, glow: true, dof: true, coneEpsilon: true, reflectionBounces: 3, aaSamples: 4 },
  { classic: true, sss: true, glow: true, dof: true, bounds: 'off', reflectionBounces: 0 },
  { shadows: false, ao: false, fog: false, reflectionBounces: 0, bounds: 'on' },
  { countEvals: true },
];

/** Compile options for each named whole-compile output; the names are stable (they key the hash file). */
const COMPILES: Record<string, CompileOptions> = {
  snippet: { target: 'snippet' },
  'snippet-baked': { target: 'snippet', bake: true },
  webgl2: { target: 'webgl2' },
  'webgl2-baked': { target: 'webgl2', bake: true },
  'webgl2-classic': { target: 'webgl2', features: { classic: true } },
  webgl1: { target: 'webgl1' },
  'webgl1-baked': { target: 'webgl1', bake: true },
  shadertoy: { target: 'shadertoy' },
  'shadertoy-baked': { target: 'shadertoy', bake: true },
  'snippet-cull-off': { target: 'snippet', culling: { enabled: false } },
  'snippet-cull-fixed-spheres': { target: 'snippet', culling: { order: 'fixed', boxes: false, lazy: false } },
  'snippet-cull-fanout2': { target: 'snippet', culling: { fanout: 2, leafGroup: 2, leafCost: 1 } },
};

const ASSEMBLED = ['webgl2', 'webgl1', 'shadertoy'] as const;

/**
 * Every output the compiler gives for every preset: each target's code (plain, baked, culling
 * styles), the assembled shader of every variant, the scene's metadata and packed uniforms, and CPU
 * evaluator samples. The byte-identical check of refactors (outputs.test.ts) hashes these, and
 * scripts/dumpOutputs.mjs writes them out to diff by hand.
 */
export function presetOutputs(): PresetOutput[] {
  const out: PresetOutput[] = [];
  for (const { id, document } of PRESETS) {
    for (const [name, options] of Object.entries(COMPILES))
      out.push({ name: `${id}.${name}`, text: compileGraph(document, options).code });
    const r = compileGraph(document, { target: 'webgl2' });
    OUTPUT_VARIANTS.forEach((v, i) => {
      for (const t of ASSEMBLED) {
        const a = r.assemble(t, v);
        out.push({ name: `${id}.${t}.v${i}`, text: `// sceneLineOffset ${a.sceneLineOffset}\n${a.code}` });
      }
    });
    out.push({ name: `${id}.scene`, text: sceneFacts(r, document) });
    out.push({ name: `${id}.cpu`, text: cpuSamples(document) });
  }
  return out;
}

/** The result's non-code fields and packed uniforms at two moments, as JSON. */
function sceneFacts(r: CompileResult, doc: SceneDocument): string {
  const pack = (time: number) => {
    const p = r.packUniforms(doc, time);
    return { ...p, params: [...p.params], bounds: [...p.bounds] };
  };
  const {
    diagnostics,
    sceneCode,
    lineMap,
    slots,
    paramVec4Count,
    boundVec4Count,
    bounded,
    usesTime,
    libraryFunctions,
  } = r;
  const facts = {
    diagnostics,
    lineMap,
    slots,
    paramVec4Count,
    boundVec4Count,
    bounded,
    usesTime,
    libraryFunctions,
    packed0: pack(0),
    packed1: pack(1.25),
  };
  return `${JSON.stringify(facts, null, 1)}\n${sceneCode}`;
}

/** Distance, material, node and primitive count on a fixed grid around the camera target, plus one ray. */
function cpuSamples(doc: SceneDocument): string {
  const ev = createEvaluator(doc);
  if (!ev.ok) return JSON.stringify(ev.diagnostics);
  const c = doc.camera?.target ?? [0, 0, 0];
  const lines: string[] = [];
  for (let i = 0; i < 64; i++) {
    // A scattered but fixed set of points up to 3 units from the target (golden-angle spiral).
    const r = 3 * Math.sqrt((i + 0.5) / 64);
    const a = i * 2.399963229728653;
    const p: Vec3 = [c[0] + r * Math.cos(a), c[1] + ((i % 7) - 3) * 0.4, c[2] + r * Math.sin(a)];
    const s = ev.value.sample(p);
    lines.push(JSON.stringify({ p, ...s, primitives: ev.value.primitivesAt(p) }));
  }
  if (doc.camera) {
    const { eye, target } = doc.camera;
    lines.push(
      JSON.stringify(
        ev.value.raycast(eye, [target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]], {
          maxSteps: 512,
          maxDistance: 100,
          epsilon: 1e-3,
        }),
      ),
    );
  }
  return lines.join('\n') + '\n';
}

/** `sha256  name` lines, one per output, in output order (the format of golden/outputs.sha256). */
export function outputHashes(outputs: readonly PresetOutput[]): string {
  return outputs.map(({ name, text }) => `${createHash('sha256').update(text).digest('hex')}  ${name}\n`).join('');
}
