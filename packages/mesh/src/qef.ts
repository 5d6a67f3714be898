/**
 * The quadratic error function of dual contouring (Ju, Losasso, Schaefer & Warren 2002, "Dual
 * contouring of Hermite data"): the point minimising the squared distances to the tangent planes
 * (n_i . (x - p_i) = 0) at a cell's crossing points, solved about their mass point with a truncated
 * pseudo-inverse so that directions the planes do not pin down stay at the mass point. One flat
 * array holds every cell's QEF (objects for a million cells keep the collector busy).
 */
export class QefSet {
  /** Per QEF: A^T A upper triangle (xx, xy, xz, yy, yz, zz), A^T b (b_i = n_i . p_i), point sum, count. */
  private data: Float64Array;

  constructor(readonly size: number) {
    this.data = new Float64Array(STRIDE * size);
  }

  /** Adds the plane through (px, py, pz) with unit normal (nx, ny, nz) to QEF `q`. */
  add(q: number, px: number, py: number, pz: number, nx: number, ny: number, nz: number): void {
    const a = this.data;
    const o = STRIDE * q;
    a[o] += nx * nx;
    a[o + 1] += nx * ny;
    a[o + 2] += nx * nz;
    a[o + 3] += ny * ny;
    a[o + 4] += ny * nz;
    a[o + 5] += nz * nz;
    const b = nx * px + ny * py + nz * pz;
    a[o + 6] += nx * b;
    a[o + 7] += ny * b;
    a[o + 8] += nz * b;
    a[o + 9] += px;
    a[o + 10] += py;
    a[o + 11] += pz;
    a[o + 12]++;
  }

  /** QEF `q`'s mass point: the mean of its points. */
  massPoint(q: number): [number, number, number] {
    const o = STRIDE * q;
    const n = Math.max(1, this.data[o + 12]);
    return [this.data[o + 9] / n, this.data[o + 10] / n, this.data[o + 11] / n];
  }

  /**
   * QEF `q`'s minimiser, eigenvalues below `relative` times the largest dropped (the rank a flat
   * patch, an edge or a corner give: 1, 2, 3).
   */
  solve(q: number, relative = 0.02): [number, number, number] {
    const m = this.massPoint(q);
    const a = this.data.subarray(STRIDE * q, STRIDE * q + 9);
    // Residual right-hand side about the mass point: A^T b - A^T A m.
    const r = [
      a[6] - (a[0] * m[0] + a[1] * m[1] + a[2] * m[2]),
      a[7] - (a[1] * m[0] + a[3] * m[1] + a[4] * m[2]),
      a[8] - (a[2] * m[0] + a[4] * m[1] + a[5] * m[2]),
    ];
    const { values, vectors } = symmetricEigen(a);
    const top = Math.max(values[0], values[1], values[2]);
    const x = [m[0], m[1], m[2]];
    for (let i = 0; i < 3; i++) {
      if (!(values[i] > relative * top)) continue;
      const v = [vectors[0][i], vectors[1][i], vectors[2][i]];
      const s = (v[0] * r[0] + v[1] * r[1] + v[2] * r[2]) / values[i];
      x[0] += s * v[0];
      x[1] += s * v[1];
      x[2] += s * v[2];
    }
    return x as [number, number, number];
  }
}

const STRIDE = 13;

/**
 * Eigen-decomposition of a symmetric 3x3 matrix (upper triangle xx, xy, xz, yy, yz, zz) by cyclic
 * Jacobi rotations (Golub & Van Loan, "Matrix Computations", section 8.5); columns of `vectors` are the eigenvectors.
 */
export function symmetricEigen(u: ArrayLike<number>): { values: number[]; vectors: number[][] } {
  const m = [
    [u[0], u[1], u[2]],
    [u[1], u[3], u[4]],
    [u[2], u[4], u[5]],
  ];
  const v = [
    [1, 0, 0],
    [0, 1, 0],
    [0, 0, 1],
  ];
  for (let sweep = 0; sweep < 12; sweep++) {
    const off = m[0][1] ** 2 + m[0][2] ** 2 + m[1][2] ** 2;
    if (off < 1e-24 * (m[0][0] ** 2 + m[1][1] ** 2 + m[2][2] ** 2 + 1e-300)) break;
    for (const [p, q] of [
      [0, 1],
      [0, 2],
      [1, 2],
    ]) {
      if (m[p][q] === 0) continue;
      const theta = (m[q][q] - m[p][p]) / (2 * m[p][q]);
      const t = Math.sign(theta || 1) / (Math.abs(theta) + Math.sqrt(theta * theta + 1));
      const c = 1 / Math.sqrt(t * t + 1);
      const s = t * c;
      for (let k = 0; k < 3; k++) {
        const mkp = m[k][p];
        const mkq = m[k][q];
        m[k][p] = c * mkp - s * mkq;
        m[k][q] = s * mkp + c * mkq;
      }
      for (let k = 0; k < 3; k++) {
        const mpk = m[p][k];
        const mqk = m[q][k];
        m[p][k] = c * mpk - s * mqk;
        m[q][k] = s * mpk + c * mqk;
      }
      for (let k = 0; k < 3; k++) {
        const vkp = v[k][p];
        const vkq = v[k][q];
        v[k][p] = c * vkp - s * vkq;
        v[k][q] = s * vkp + c * vkq;
      }
    }
  }
  return { values: [m[0][0], m[1][1], m[2][2]], vectors: v };
}
