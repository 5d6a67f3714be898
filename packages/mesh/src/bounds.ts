import { createSceneField, type SceneField } from '@sdfgraph/compiler';
import { formatDiagnostics, type SceneDocument } from '@sdfgraph/graph';
import { boxDistance } from './grid.js';
import { MAX_RESOLUTION, MeshError, MIN_RESOLUTION, type Box } from './types.js';

/** The scene's objects as a field (the ground plane split off), or MeshError('invalid'). */
export function objectsField(doc: SceneDocument, time = 0): SceneField {
  const f = createSceneField(doc, time, { objectsOnly: true });
  if (!f.ok)
    throw new MeshError(
      'invalid',
      `The scene cannot be meshed because it does not compile:\n${formatDiagnostics(f.diagnostics)}`,
    );
  return f.value;
}

/** Cells of the scan that tightens the compiler's bounding sphere to a box. */
const SCAN = 24;

/**
 * The box to mesh by default: the compiler's bound of the objects (the ground plane it splits off
 * is left out), tightened by a coarse scan: a scan cell holds surface only if its centre distance is
 * within its half diagonal times the Lipschitz bound, so the cells that may are kept and the rest of
 * the sphere's cube dropped. Throws MeshError('unbounded') for a scene with no finite bound.
 */
export function sceneBounds(doc: SceneDocument, time = 0): Box {
  return boundsOf(objectsField(doc, time));
}

export function boundsOf(f: SceneField): Box {
  const b = f.bound;
  if (!b) {
    throw new MeshError(
      'unbounded',
      'The scene has no finite bound (an infinite repetition or a plane without other objects?), so there is ' +
        'nothing closed to mesh. Give the box to mesh: --bounds X0,Y0,Z0:X1,Y1,Z1 on the command line, or the ' +
        'bounds fields in the editor.',
    );
  }
  const r = b.radius * (1 + 1e-6) + 1e-6;
  const cube: Box = {
    min: [b.center[0] - r, b.center[1] - r, b.center[2] - r],
    max: [b.center[0] + r, b.center[1] + r, b.center[2] + r],
  };
  const step = (2 * r) / SCAN;
  const reach = ((step * Math.sqrt(3)) / 2) * Math.max(1, f.lipschitz) * 1.001;
  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  for (let k = 0; k < SCAN; k++)
    for (let j = 0; j < SCAN; j++)
      for (let i = 0; i < SCAN; i++) {
        const c = [cube.min[0] + (i + 0.5) * step, cube.min[1] + (j + 0.5) * step, cube.min[2] + (k + 0.5) * step];
        const d = f.distance(c[0], c[1], c[2]);
        // Inside cells count too: a solid is bounded by its surface, but a surface coarser than the scan is not seen.
        if (d > reach) continue;
        [i, j, k].forEach((n, a) => {
          lo[a] = Math.min(lo[a], cube.min[a] + n * step);
          hi[a] = Math.max(hi[a], cube.min[a] + (n + 1) * step);
        });
      }
  if (lo[0] > hi[0]) throw new MeshError('bounds', "The scene's objects are empty: there is no surface to mesh.");
  // One scan cell larger on each side (within the sphere's cube): the Lipschitz factors of fractal
  // estimates are empirical, and a thin part beyond a kept cell would otherwise be cut by the box.
  return {
    min: lo.map((x, a) => Math.max(cube.min[a], x - step)) as Box['min'],
    max: hi.map((x, a) => Math.min(cube.max[a], x + step)) as Box['max'],
  };
}

/** Checks a user's box: finite corners, positive size on every axis; returns it or throws MeshError('bounds'). */
export function checkBounds(box: Box): Box {
  const ok = [0, 1, 2].every(
    (a) => Number.isFinite(box.min[a]) && Number.isFinite(box.max[a]) && box.max[a] > box.min[a],
  );
  if (!ok)
    throw new MeshError(
      'bounds',
      `The bounds ${box.min.join(',')}:${box.max.join(',')} are not a box: each of x, y, z needs a finite low ` +
        `corner below its high corner, e.g. -1,-1,-1:1,1,1.`,
    );
  return box;
}

/** Checks a resolution; returns it or throws MeshError('resolution'). */
export function checkResolution(n: number): number {
  if (!(Number.isInteger(n) && n >= MIN_RESOLUTION && n <= MAX_RESOLUTION)) {
    throw new MeshError(
      'resolution',
      `The resolution must be a whole number of cells from ${MIN_RESOLUTION} to ${MAX_RESOLUTION} along the longest side of the bounds (got ${n}).`,
    );
  }
  return n;
}

/** Cells of the scan behind estimateTriangles. */
const ESTIMATE = 40;

/**
 * About how many triangles meshing at `resolution` gives (within some 20 % on smooth shapes): the
 * surface's crossings of a coarse grid, times two triangles each, scaled by the square of the
 * resolution ratio (crossings grow with the area in cells). Quick enough for a dialog (40^3 distances).
 */
export function estimateTriangles(doc: SceneDocument, resolution: number, bounds?: Box): number {
  checkResolution(resolution);
  const f = objectsField(doc);
  const box = bounds ? checkBounds(bounds) : boundsOf(f);
  const n = Math.min(ESTIMATE, resolution);
  const size = Math.max(...[0, 1, 2].map((a) => box.max[a] - box.min[a]));
  const step = size / n;
  const counts = [0, 1, 2].map((a) => Math.max(1, Math.ceil((box.max[a] - box.min[a]) / step)) + 3);
  const values = new Float64Array(counts[0] * counts[1] * counts[2]);
  let i = 0;
  for (let k = 0; k < counts[2]; k++)
    for (let j = 0; j < counts[1]; j++)
      for (let l = 0; l < counts[0]; l++, i++) {
        const p = [box.min[0] + (l - 1) * step, box.min[1] + (j - 1) * step, box.min[2] + (k - 1) * step];
        values[i] = Math.max(f.distance(p[0], p[1], p[2]), boxDistance(box, p[0], p[1], p[2]));
      }
  let crossings = 0;
  const strides = [1, counts[0], counts[0] * counts[1]];
  for (let k = 0; k < counts[2]; k++)
    for (let j = 0; j < counts[1]; j++)
      for (let l = 0; l < counts[0]; l++) {
        const at = l + strides[1] * j + strides[2] * k;
        const coord = [l, j, k];
        for (let a = 0; a < 3; a++)
          if (coord[a] + 1 < counts[a] && values[at] < 0 !== values[at + strides[a]] < 0) crossings++;
      }
  return Math.round(2 * crossings * (resolution / n) ** 2);
}
