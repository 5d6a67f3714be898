import type { CompileCustom } from './types.js';

/**
 * The adapter from a GLSL definition to a CustomShape (see ./types.ts). Until the GLSL checker is
 * wired in, every GLSL definition is refused with a diagnostic at its code, so a file that has one
 * compiles to a clear message instead of a crash.
 */
export const compileCustom: CompileCustom = (def) => ({
  ok: false,
  diagnostics: [
    {
      severity: 'error',
      code: 'custom-unsupported',
      path: `${def.path}.glsl.code`,
      message: `Definition "${def.id}" is written in GLSL, which this version of the compiler cannot compile yet.`,
    },
  ],
});
