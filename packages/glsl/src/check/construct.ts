import type { AstNode } from '@shaderfrog/glsl-parser/ast/index.js';
import { componentCount, isMatrix, isScalar, isTypeName } from '../glslTypes.js';
import type { Expr } from '../types.js';
import { CheckError } from './scope.js';

/**
 * Constructors (GLSL ES 3.00 §5.4): `float(x)`, `vec3(1.0)`, `vec4(p, 1.0)`, `mat2(c, -s, s, c)`. Scalar
 * arguments of any scalar type are converted (§5.4.1); a single scalar fills a vector or a matrix's diagonal;
 * otherwise the arguments' components are used in order, and there must be enough of them and no argument
 * left unused. Arguments are scalars or vectors (a matrix only to copy one of its own type).
 */
export function checkConstruct(node: AstNode, callee: AstNode & { type: 'type_specifier' }, args: Expr[]): Expr {
  const spec = callee.specifier as AstNode;
  const name =
    spec.type === 'keyword'
      ? spec.token
      : spec.type === 'identifier' || spec.type === 'type_name'
        ? spec.identifier
        : '';
  if (callee.quantifier) throw new CheckError(node, 'Arrays are not supported in a node body');
  if (!isTypeName(name))
    throw new CheckError(
      node,
      `The type ${name} is not supported: use float, int, bool, vec2, vec3, vec4, mat2 or mat3`,
    );
  if (args.length === 0) throw new CheckError(node, `${name}() needs arguments`);
  const type = name;
  if (isScalar(type)) {
    if (args.length !== 1 || isMatrix(args[0]!.type))
      throw new CheckError(node, `${type}(...) takes one scalar or vector`);
    return { kind: 'construct', type, args };
  }
  if (args.length === 1 && isScalar(args[0]!.type)) return { kind: 'construct', type, args };
  if (args.length === 1 && args[0]!.type === type) return { kind: 'construct', type, args };
  const need = componentCount(type);
  let have = 0;
  for (const [i, a] of args.entries()) {
    if (isMatrix(a.type)) throw new CheckError(node, `${type}(...) cannot take a ${a.type} among other arguments`);
    if (have >= need)
      throw new CheckError(node, `${type}(...) has more arguments than it needs: argument ${i + 1} is unused`);
    have += componentCount(a.type);
  }
  if (have < need) throw new CheckError(node, `${type}(...) needs ${need} components, these arguments give ${have}`);
  return { kind: 'construct', type, args };
}
