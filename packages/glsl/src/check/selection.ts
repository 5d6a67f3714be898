import type { AstNode } from '@shaderfrog/glsl-parser/ast/index.js';
import { componentCount, isMatrix, isVector, matrixSize, vectorOf } from '../glslTypes.js';
import type { Expr, GlslType } from '../types.js';
import { CheckError } from './scope.js';

// The three component name sets of §5.5; one swizzle may not mix them.
const SETS = ['xyzw', 'rgba', 'stpq'];

/** `v.xzy`: GLSL ES 3.00 §5.5. The base must be a vector; each letter names a component it has. */
export function checkSwizzle(node: AstNode & { type: 'field_selection' }, base: Expr): Expr {
  const sel = node.selection as AstNode;
  const text = sel.type === 'identifier' ? sel.identifier : sel.type === 'literal' ? sel.literal : '';
  if (!isVector(base.type))
    throw new CheckError(node, `.${text} needs a vector; ${base.type} has no components to select`);
  const set = SETS.find((s) => [...text].every((c) => s.includes(c)));
  if (!set || text.length < 1 || text.length > 4)
    throw new CheckError(
      node,
      `.${text} is not a swizzle: use 1 to 4 of x y z w (or r g b a, or s t p q), one set at a time`,
    );
  const components = [...text].map((c) => set.indexOf(c));
  const size = componentCount(base.type);
  const bad = components.findIndex((c) => c >= size);
  if (bad >= 0) throw new CheckError(node, `${base.type} has no component .${text[bad]}`);
  return { kind: 'swizzle', type: vectorOf(components.length), base, components, text };
}

/** `v[1]`, `m[0]`: §5.7. The index must be a constant int within range, so no out-of-range read can happen. */
export function checkIndex(node: AstNode & { type: 'quantifier' }, base: Expr): Expr {
  const size = isVector(base.type) ? componentCount(base.type) : isMatrix(base.type) ? matrixSize(base.type) : 0;
  if (!size)
    throw new CheckError(node, `${base.type} cannot be indexed (there are no arrays; index vectors and matrices)`);
  const e = node.expression as AstNode;
  if (e.type !== 'int_constant')
    throw new CheckError(node, 'Index with a constant int, as in v[1]; use a swizzle (v.y) where you can');
  const index = Number(e.token);
  if (!(index >= 0 && index < size))
    throw new CheckError(node, `Index ${e.token} is out of range for ${base.type} (0 to ${size - 1})`);
  const type: GlslType = isMatrix(base.type) ? vectorOf(size) : 'float';
  return { kind: 'index', type, base, index };
}
