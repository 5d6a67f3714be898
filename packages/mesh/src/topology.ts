/** Directed edges a -> b of a triangle list, grouped by a (compressed rows). */
function directedEdges(indices: Uint32Array, vertices: number): { start: Uint32Array; to: Uint32Array } {
  const start = new Uint32Array(vertices + 1);
  for (let t = 0; t < indices.length; t++) start[indices[t] + 1]++;
  for (let v = 0; v < vertices; v++) start[v + 1] += start[v];
  const fill = start.slice(0, vertices);
  const to = new Uint32Array(indices.length);
  for (let t = 0; t < indices.length; t += 3)
    for (let k = 0; k < 3; k++) to[fill[indices[t + k]]++] = indices[t + ((k + 1) % 3)];
  return { start, to };
}

/** How many directed edges a -> b there are. */
function count(e: { start: Uint32Array; to: Uint32Array }, a: number, b: number): number {
  let n = 0;
  for (let i = e.start[a]; i < e.start[a + 1]; i++) if (e.to[i] === b) n++;
  return n;
}

/**
 * Whether the triangles form a closed, consistently oriented 2-manifold surface: every edge in
 * exactly two triangles that run along it in opposite directions, and no triangle with a repeated corner.
 */
export function isClosedManifold(indices: Uint32Array, vertices: number): boolean {
  if (indices.length === 0) return false;
  for (let t = 0; t < indices.length; t += 3) {
    const [a, b, c] = [indices[t], indices[t + 1], indices[t + 2]];
    if (a === b || b === c || a === c) return false;
  }
  const e = directedEdges(indices, vertices);
  for (let a = 0; a < vertices; a++)
    for (let i = e.start[a]; i < e.start[a + 1]; i++) {
      const b = e.to[i];
      if (count(e, a, b) !== 1 || count(e, b, a) !== 1) return false;
    }
  return true;
}

/** V - E + F over the vertices the triangles use (2 for a sphere, 0 for a torus), for a closed mesh. */
export function eulerCharacteristic(indices: Uint32Array): number {
  const used = new Set(indices);
  return used.size - indices.length / 2 + indices.length / 3;
}

/** Area-weighted vertex normals (each triangle adds its cross product to its corners). */
export function vertexNormals(positions: ArrayLike<number>, indices: Uint32Array): Float32Array {
  const acc = new Float64Array(positions.length);
  for (let t = 0; t < indices.length; t += 3) {
    const a = 3 * indices[t];
    const b = 3 * indices[t + 1];
    const c = 3 * indices[t + 2];
    const ux = positions[b] - positions[a];
    const uy = positions[b + 1] - positions[a + 1];
    const uz = positions[b + 2] - positions[a + 2];
    const vx = positions[c] - positions[a];
    const vy = positions[c + 1] - positions[a + 1];
    const vz = positions[c + 2] - positions[a + 2];
    const nx = uy * vz - uz * vy;
    const ny = uz * vx - ux * vz;
    const nz = ux * vy - uy * vx;
    for (const v of [a, b, c]) {
      acc[v] += nx;
      acc[v + 1] += ny;
      acc[v + 2] += nz;
    }
  }
  const out = new Float32Array(positions.length);
  for (let v = 0; v < out.length; v += 3) {
    const len = Math.hypot(acc[v], acc[v + 1], acc[v + 2]) || 1;
    for (let k = 0; k < 3; k++) out[v + k] = acc[v + k] / len;
  }
  return out;
}

/** Enclosed volume and surface area of a closed mesh (divergence theorem: sum of signed tetrahedra). */
export function volumeAndArea(positions: ArrayLike<number>, indices: Uint32Array): { volume: number; area: number } {
  let volume = 0;
  let area = 0;
  for (let t = 0; t < indices.length; t += 3) {
    const [a, b, c] = [3 * indices[t], 3 * indices[t + 1], 3 * indices[t + 2]];
    const p = [positions[a], positions[a + 1], positions[a + 2]];
    const q = [positions[b], positions[b + 1], positions[b + 2]];
    const r = [positions[c], positions[c + 1], positions[c + 2]];
    const cx = q[1] * r[2] - q[2] * r[1];
    const cy = q[2] * r[0] - q[0] * r[2];
    const cz = q[0] * r[1] - q[1] * r[0];
    volume += (p[0] * cx + p[1] * cy + p[2] * cz) / 6;
    const u = [q[0] - p[0], q[1] - p[1], q[2] - p[2]];
    const v = [r[0] - p[0], r[1] - p[1], r[2] - p[2]];
    area += Math.hypot(u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]) / 2;
  }
  return { volume, area };
}
