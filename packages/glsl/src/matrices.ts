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
