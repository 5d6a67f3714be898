import { checkCustomFunction, compileCustomCpu, printCustomFunction, type CustomError } from '@sdfgraph/glsl';
import type { Diagnostic } from '@sdfgraph/graph';
import type { CompileCustom, GlslDefinitionInput } from './types.js';

/**
 * The adapter from a GLSL definition to a CustomShape (see ./types.ts): @sdfgraph/glsl checks the body
 * (the safe subset of GLSL ES that both WebGL versions accept), prints it under the compiler's names and
 * interprets the same checked tree on the CPU. Colour params are vec3 to the body. A rejected body gives one
 * diagnostic per problem at `definitions[i].glsl.code`, with its line in the message; nothing throws.
 */
export const compileCustom: CompileCustom = (def) => {
  const signature = {
    params: def.params.map((p) => ({
      name: p.name,
      type: p.type === 'float' ? ('float' as const) : ('vec3' as const),
    })),
    shapes: def.shapes,
  };
  const checked = checkCustomFunction(def.code, signature);
  if (!checked.ok) return { ok: false, diagnostics: checked.errors.map((e) => codeDiagnostic(def, e)) };
  const fn = checked.fn;
  const cpu = compileCustomCpu(fn);
  const bound = def.bound ? { center: def.bound.center, radius: def.bound.radius } : null;
  return {
    ok: true,
    shape: {
      glsl: (name, shapeFunctions) => printCustomFunction(fn, { name, shapeNames: shapeFunctions }),
      cpu: (p, args, shapes) => cpu(p, args, shapes),
      lipschitz: () => def.lipschitz,
      bounds: () => bound,
    },
  };
};

/** A body's problem as a compile diagnostic the editor can place: the definition, the code's path, the line. */
function codeDiagnostic(def: GlslDefinitionInput, e: CustomError): Diagnostic {
  return {
    severity: 'error',
    code: 'custom-glsl',
    path: `${def.path}.glsl.code`,
    definition: def.id,
    message: `Definition "${def.name}", line ${e.line}: ${e.message}`,
  };
}
