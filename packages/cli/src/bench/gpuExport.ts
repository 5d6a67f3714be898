import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { compileGraph, type CullStyle } from '@sdfgraph/compiler';
import type { SceneDocument } from '@sdfgraph/graph';
import {
  cameraFromDocument,
  featuresOf,
  frameUniforms,
  normalizeOptions,
  optionsFromSettings,
  sceneCodeResult,
} from '@sdfgraph/renderer';
import { bakedScene, compileScaling, countingScene } from './instrument.js';
import { boundsOption, MODE_OPTIONS, type BenchMode } from './modes.js';
import { referenceSource, shadertoyExport, type ReferenceKind } from './reference.js';
import { shadertoyWebgl2 } from './rawShader.js';
import { scalingScene } from './scenes.js';

/**
 * Scene files for the native GPU benchmark (bench/gpu/sdfbench.c): the compiler's webgl2 shader and
 * every uniform value, in a line format a small C program reads without a JSON parser:
 *
 *   sdfgraph-gpu 1
 *   name <preset>            mode <paper|fast>       size <w> <h>       count <0|1>
 *   u <uniform> <n> <v1> ... <vn>     (n floats; the program asks GL for the type)
 *   shader
 *   <the fragment shader source, to the end of the file>
 *
 * count 1 files are the countEvals build (R + 256 G + 65536 B evaluations per pixel), so the native run
 * can check that a GPU makes the same evaluations as the browser.
 */
export function gpuSceneText(
  id: string,
  doc: SceneDocument,
  mode: BenchMode,
  size: [number, number],
  count: boolean,
  scene?: ReturnType<typeof bakedScene>,
): string {
  const result = scene ? sceneCodeResult(scene) : compileGraph(doc, { target: 'webgl2' });
  if (!result.ok) throw new Error(`preset ${id} does not compile`);
  const options = normalizeOptions({
    ...optionsFromSettings(doc.render).options,
    ...MODE_OPTIONS[mode],
    ...boundsOption(!!scene),
    countEvals: count,
  });
  const shader = result.assemble('webgl2', featuresOf(options));
  const uniforms = frameUniforms({
    options,
    camera: cameraFromDocument(doc),
    packed: result.packUniforms(doc, 0),
    bounded: result.bounded,
    width: size[0],
    height: size[1],
    frame: 0,
    time: 0,
  });
  return sceneFileText(id, mode, size, count, uniforms, shader.code);
}

/** The scene file format above, from its parts. */
function sceneFileText(
  id: string,
  mode: string,
  size: [number, number],
  count: boolean,
  uniforms: Record<string, number | boolean | ArrayLike<number>>,
  shader: string,
): string {
  const lines = [
    'sdfgraph-gpu 1',
    `name ${id}`,
    `mode ${mode}`,
    `size ${size[0]} ${size[1]}`,
    `count ${count ? 1 : 0}`,
  ];
  for (const [name, value] of Object.entries(uniforms)) {
    const v = typeof value === 'boolean' ? [value ? 1 : 0] : typeof value === 'number' ? [value] : Array.from(value);
    lines.push(`u ${name} ${v.length} ${v.map((x) => String(Math.fround(x))).join(' ')}`);
  }
  lines.push('shader');
  return lines.join('\n') + '\n' + shader;
}

/**
 * The reference comparison's three shaders of a preset as scene files (mode `editor`, `shadertoy`,
 * `reference`): the editor's with the renderer's default options for the document, assembled as
 * RaymarchRenderer assembles it (featuresOf), and the two Shadertoy-style ones in the harness's
 * WebGL2 wrapper with iResolution set to the size.
 */
export function referenceSceneText(
  id: string,
  doc: SceneDocument,
  kind: ReferenceKind,
  size: [number, number],
): string {
  if (kind !== 'editor') {
    const source = kind === 'shadertoy' ? shadertoyExport(doc) : referenceSource(id);
    return sceneFileText(
      id,
      kind,
      size,
      false,
      { iResolution: [size[0], size[1], 1], iTime: 0, iFrame: 0 },
      shadertoyWebgl2(source),
    );
  }
  const result = compileGraph(doc, { target: 'webgl2' });
  if (!result.ok) throw new Error(`preset ${id} does not compile`);
  const options = normalizeOptions(optionsFromSettings(doc.render).options);
  const shader = result.assemble('webgl2', featuresOf(options));
  const uniforms = frameUniforms({
    options,
    camera: cameraFromDocument(doc),
    packed: result.packUniforms(doc, 0),
    bounded: result.bounded,
    width: size[0],
    height: size[1],
    frame: 0,
    time: 0,
  });
  return sceneFileText(id, kind, size, false, uniforms, shader.code);
}

/** Writes `<preset>.<kind>.txt` for each preset with a reference and each kind into `dir`; returns the file names. */
export function writeReferenceScenes(
  dir: string,
  presets: readonly { id: string; document: SceneDocument }[],
  size: [number, number],
): string[] {
  mkdirSync(dir, { recursive: true });
  return presets.flatMap((p) =>
    (['editor', 'shadertoy', 'reference'] as const).map((kind) => {
      const name = `${p.id}.${kind}.txt`;
      writeFileSync(join(dir, name), referenceSceneText(p.id, p.document, kind, size));
      return name;
    }),
  );
}

/** A scene file to write: its name, whether it is a counting build, and its scene code (else the document's own compile). */
type Variant = [id: string, count: boolean, scene?: ReturnType<typeof bakedScene>];

/** Writes `<id>.<mode>[.count].txt` for each variant of `doc` into `dir`; returns the file names. */
function writeVariants(
  dir: string,
  doc: SceneDocument,
  mode: BenchMode,
  size: [number, number],
  variants: readonly Variant[],
): string[] {
  return variants.map(([id, count, scene]) => {
    const name = `${id}.${mode}${count ? '.count' : ''}.txt`;
    writeFileSync(join(dir, name), gpuSceneText(id, doc, mode, size, count, scene));
    return name;
  });
}

/** Writes `<preset>.<mode>[.count].txt` for every preset into `dir`; returns the file names. */
export function writeGpuScenes(
  dir: string,
  presets: readonly { id: string; document: SceneDocument }[],
  size: [number, number],
): string[] {
  mkdirSync(dir, { recursive: true });
  const files: string[] = [];
  for (const p of presets) {
    for (const mode of ['paper', 'fast'] as const) {
      files.push(
        ...writeVariants(dir, p.document, mode, size, [
          [p.id, false],
          [p.id, true],
        ]),
      );
    }
  }
  // The scaling scenes, baked as in benchScaling: timing, evaluation counts and primitive counts.
  for (const n of [16, 64, 256]) {
    const doc = scalingScene(n);
    for (const mode of ['paper', 'fast'] as const) {
      const baked = compileScaling(doc, mode);
      files.push(
        ...writeVariants(dir, doc, mode, size, [
          [`scaling-${n}`, false, bakedScene(baked, doc)],
          [`scaling-${n}`, true, bakedScene(baked, doc)],
          [`scaling-${n}-primitives`, true, countingScene(baked, doc, 0)],
        ]),
      );
    }
  }
  return files;
}

/**
 * Culling styles to compare on a GPU (packages/compiler/src/plan/cullPlan.ts): the shipped one
 * (nearest), none (the paper's plain union) and alternatives whose cost depends on how a GPU
 * branches, which a software renderer cannot show (it runs both sides of every branch).
 */
export const CULL_STYLES: Record<string, Partial<CullStyle>> = {
  none: { enabled: false },
  nearest: {},
  'nearest-exact': { lazy: false },
  'nearest-spheres': { boxes: false, lazy: false },
  'nearest-leaves8': { leafGroup: 8 },
  fixed: { order: 'fixed' },
};

/**
 * Writes `cull-<n>-<style>.fast.txt` for every culling style and scaling scene into `dir` (fast mode,
 * baked as in benchScaling), and with `counts` the countEvals build and the builds that count
 * primitive evaluations and culling-bound distances per pixel too.
 */
export function writeCullStyleScenes(dir: string, size: [number, number], counts: boolean): string[] {
  mkdirSync(dir, { recursive: true });
  const files: string[] = [];
  for (const n of [16, 64, 256]) {
    const doc = scalingScene(n);
    for (const [style, culling] of Object.entries(CULL_STYLES)) {
      const baked = compileGraph(doc, { bake: true, culling });
      const id = `cull-${n}-${style}`;
      const variants: Variant[] = [[id, false, bakedScene(baked, doc)]];
      if (counts)
        variants.push(
          [id, true, bakedScene(baked, doc)],
          [`${id}-primitives`, true, countingScene(baked, doc, 0)],
          [`${id}-bounds`, true, countingScene(baked, doc, 0, 'bounds')],
        );
      files.push(...writeVariants(dir, doc, 'fast', size, variants));
    }
  }
  return files;
}
