import type { Definition, Diagnostic } from '@sdfgraph/graph';
import { compileCustom } from '../kinds/custom/adapter.js';
import type { CustomShape } from '../kinds/custom/types.js';

/**
 * A GLSL definition through the custom-shape adapter (kinds/custom/adapter.ts). An adapter that throws is
 * reported as a diagnostic at the definition's code, so a bad body never crashes a compile.
 */
export function lowerCustom(
  def: Definition,
  path: string,
): { ok: true; shape: CustomShape } | { ok: false; diagnostics: Diagnostic[] } {
  if (!def.glsl) throw new Error(`internal: definition ${def.id} has no GLSL body`);
  try {
    return compileCustom({
      id: def.id,
      name: def.name,
      params: def.params.map((p) => ({ name: p.name, type: p.type })),
      shapes: [...def.shapes],
      code: def.glsl.code,
      lipschitz: def.glsl.lipschitz ?? 1,
      ...(def.glsl.bound ? { bound: def.glsl.bound } : {}),
      path,
    });
  } catch (e) {
    const reason = e instanceof Error ? e.message : String(e);
    return {
      ok: false,
      diagnostics: [
        {
          severity: 'error',
          code: 'custom-failed',
          path: `${path}.glsl.code`,
          message: `The GLSL of definition "${def.name}" could not be compiled: ${reason}`,
        },
      ],
    };
  }
}
