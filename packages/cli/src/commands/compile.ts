import { compileGraph, type Target } from '@sdfgraph/compiler';
import { formatDiagnostics } from '@sdfgraph/graph';
import { documentFeatures, documentUniforms } from '@sdfgraph/renderer/settings';
import { readScene, UserError, writeOut } from '../io.js';

const TARGETS: Target[] = ['webgl2', 'webgl1', 'snippet', 'shadertoy'];

/** `sdfgraph compile FILE [--target T] [--bake] [-o OUT]`. */
export function compileCommand(file: string, opts: { target?: string; bake?: boolean; output?: string }): number {
  const target = (opts.target ?? 'webgl2') as Target;
  if (!TARGETS.includes(target))
    throw new UserError(`unknown target "${opts.target}"; choose one of ${TARGETS.join(', ')}`);
  const doc = readScene(file);
  // Shadertoy has no uniforms: bake the scene's saved camera and render options into the export.
  // Full shaders are the variant the document's render options choose (as the editor draws it).
  const r = compileGraph(doc, {
    target,
    bake: opts.bake ?? false,
    features: documentFeatures(doc),
    templateUniforms: target === 'shadertoy' ? documentUniforms(doc) : undefined,
  });
  const warnings = r.diagnostics.filter((d) => d.severity === 'warning');
  if (warnings.length) process.stderr.write(formatDiagnostics(warnings) + '\n');
  if (!r.ok)
    throw new UserError(
      `cannot compile ${file}:\n${formatDiagnostics(r.diagnostics.filter((d) => d.severity === 'error'))}`,
    );
  writeOut(r.code, opts.output);
  return 0;
}
