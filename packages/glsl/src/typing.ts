import { isMatrix, isScalar, isVector, matrixSize } from './glslTypes.js';
import type { BinaryOp, GlslType } from './types.js';

/**
 * Result types of the operators (GLSL ES 3.00 §5.9), or a message saying why the operands do not fit.
 * ES 3.00 has no implicit conversions (§4.1.10), so `1 * p` is an error: int and float never mix.
 */
export function binaryType(op: BinaryOp, l: GlslType, r: GlslType): GlslType | string {
  const pair = `${l} ${op} ${r}`;
  switch (op) {
    case '&&':
    case '||':
    case '^^':
      return l === 'bool' && r === 'bool' ? 'bool' : `${op} needs two bools, not ${l} and ${r}`;
    case '<':
    case '>':
    case '<=':
    case '>=':
      return l === r && (l === 'float' || l === 'int')
        ? 'bool'
        : `${op} compares two floats or two ints, not ${l} and ${r} (for vectors compare components)`;
    case '==':
    case '!=':
      return l === r ? 'bool' : `${op} needs two values of one type, not ${l} and ${r}`;
    case '%':
      // ES 1.00 reserves % (§5.1), and scenes also compile for WebGL 1.
      return '% is not available in GLSL ES 1.00 (WebGL 1): use mod(x, y) on floats';
    default:
      return arithmeticType(op, l, r) ?? `${pair} is not defined${mixHint(l, r)}`;
  }
}

/** + - * / (§5.9): same types component-wise, a float scalar with a float vector or matrix, and the linear-algebra products (§5.10). */
function arithmeticType(op: '+' | '-' | '*' | '/', l: GlslType, r: GlslType): GlslType | undefined {
  if (l === 'bool' || r === 'bool') return undefined;
  if (l === r) return l;
  if (l === 'float' && !isScalar(r)) return r;
  if (r === 'float' && !isScalar(l)) return l;
  if (op !== '*') return undefined;
  if (isMatrix(l) && isVector(r) && matrixSize(l) === vectorSize(r)) return r;
  if (isVector(l) && isMatrix(r) && matrixSize(r) === vectorSize(l)) return l;
  return undefined;
}

const vectorSize = (t: GlslType): number => Number(t.slice(3));

function mixHint(l: GlslType, r: GlslType): string {
  if ((l === 'int' && r !== 'int') || (r === 'int' && l !== 'int'))
    return ': GLSL does not convert int to float by itself (write 2.0, not 2, or float(i))';
  return '';
}
