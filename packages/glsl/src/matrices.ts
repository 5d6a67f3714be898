/**
 * Matrix maths on column-major arrays (GLSL ES 3.00 §5.4.2: `m[c][r]` is element `c * n + r`), for 2x2 and
 * 3x3 matrices. Products follow §5.10: matrix * vector treats the vector as a column, vector * matrix as a row.
 */

const sizeOf = (m: readonly number[]): number => (m.length === 4 ? 2 : 3);

/** `m * v`: result row r is the dot product of row r of m with v. */
export function matTimesVec(m: readonly number[], v: readonly number[]): number[] {
  const n = sizeOf(m);
  return Array.from({ length: n }, (_, r) => {
    let s = 0;
    for (let c = 0; c < n; c++) s += m[c * n + r]! * v[c]!;
    return s;
  });
}

/** `v * m`: result component c is the dot product of v with column c of m. */
export function vecTimesMat(v: readonly number[], m: readonly number[]): number[] {
  const n = sizeOf(m);
  return Array.from({ length: n }, (_, c) => {
    let s = 0;
    for (let r = 0; r < n; r++) s += v[r]! * m[c * n + r]!;
    return s;
  });
}

/** `a * b`, the linear-algebraic product. */
export function matTimesMat(a: readonly number[], b: readonly number[]): number[] {
  const n = sizeOf(a);
  const out = new Array<number>(n * n).fill(0);
  for (let c = 0; c < n; c++)
    for (let r = 0; r < n; r++) {
      let s = 0;
      for (let k = 0; k < n; k++) s += a[k * n + r]! * b[c * n + k]!;
      out[c * n + r] = s;
    }
  return out;
}

export function transpose(m: readonly number[]): number[] {
  const n = sizeOf(m);
  return m.map((_, i) => m[(i % n) * n + Math.floor(i / n)]!);
}

export function matrixDeterminant(m: readonly number[]): number {
  if (m.length === 4) return m[0]! * m[3]! - m[2]! * m[1]!;
  const [a, b, c, d, e, f, g, h, i] = m as [number, number, number, number, number, number, number, number, number];
  // Column-major: columns (a b c), (d e f), (g h i); expansion along the first column.
  return a * (e * i - h * f) - b * (d * i - g * f) + c * (d * h - g * e);
}

/** The inverse by the adjugate over the determinant (Cramer's rule); GLSL leaves a singular matrix undefined. */
export function matrixInverse(m: readonly number[]): number[] {
  const det = matrixDeterminant(m);
  if (m.length === 4) return [m[3]! / det, -m[1]! / det, -m[2]! / det, m[0]! / det];
  const n = 3;
  const at = (c: number, r: number) => m[((c + 3) % 3) * n + ((r + 3) % 3)]!;
  const out = new Array<number>(9);
  // inverse[c][r] = cofactor of element (row c, column r) / det; the cyclic index form gives the signs.
  for (let c = 0; c < 3; c++)
    for (let r = 0; r < 3; r++)
      out[c * n + r] = (at(r + 1, c + 1) * at(r + 2, c + 2) - at(r + 2, c + 1) * at(r + 1, c + 2)) / det;
  return out;
}
