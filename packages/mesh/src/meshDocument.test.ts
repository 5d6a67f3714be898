import { describe, expect, it } from 'vitest';
import { createSceneField } from '@sdfgraph/compiler';
import { meshDocument } from './meshDocument.js';
import { eulerCharacteristic, isClosedManifold, volumeAndArea } from './topology.js';
import { crossingPairs } from './testing/intersections.js';
import { manifoldCheck } from './testing/manifold.js';
import { preset, single, withParam } from './testing/scenes.js';
import type { MeshData, MeshStats } from './types.js';

/** The grid step meshDocument used: the longest side of the bounds over the resolution. */
const cellOf = (stats: MeshStats, resolution: number) =>
  Math.max(...[0, 1, 2].map((a) => stats.bounds.max[a] - stats.bounds.min[a])) / resolution;

/** The largest |distance| of any vertex, in cells, from the scene's CPU field (objects only). */
function worstDistance(doc: Parameters<typeof meshDocument>[0], mesh: MeshData, cell: number): number {
  const f = createSceneField(doc, 0, { objectsOnly: true });
  if (!f.ok) throw new Error('invalid scene');
  let worst = 0;
  for (let v = 0; v < mesh.positions.length; v += 3)
    worst = Math.max(
      worst,
      Math.abs(f.value.distance(mesh.positions[v], mesh.positions[v + 1], mesh.positions[v + 2])),
    );
  return worst / cell;
}

describe('meshDocument: a unit sphere at resolution 128', () => {
  for (const method of ['dual-contouring', 'marching-cubes'] as const) {
    it(`${method}: closed, Euler characteristic 2, volume and area within 0.5 %, vertices within 0.1 cell`, async () => {
      const doc = single('sdf.sphere', { radius: 1 });
      const { mesh, stats } = await meshDocument(doc, { resolution: 128, method, colors: false });
      expect(stats.closed).toBe(true);
      expect(isClosedManifold(mesh.indices, stats.vertices)).toBe(true);
      expect(eulerCharacteristic(mesh.indices)).toBe(2);
      expect((await manifoldCheck(mesh)).genus).toBe(0);
      const { volume, area } = volumeAndArea(mesh.positions, mesh.indices);
      // Measured: DC 4.18902 / 12.5671, MC 4.18829 / 12.5656 (exact 4.18879 / 12.5664).
      expect(Math.abs(volume / ((4 / 3) * Math.PI) - 1)).toBeLessThan(0.005);
      expect(Math.abs(area / (4 * Math.PI) - 1)).toBeLessThan(0.005);
      expect(worstDistance(doc, mesh, cellOf(stats, 128))).toBeLessThan(0.1);
      expect(stats.triangles).toBe(mesh.indices.length / 3);
    });
  }
});

describe('meshDocument: topology and sharp features', () => {
  it('a torus has Euler characteristic 0', async () => {
    const { mesh, stats } = await meshDocument(single('sdf.torus', { majorRadius: 1, minorRadius: 0.3 }), {
      resolution: 40,
      colors: false,
    });
    expect(stats.closed).toBe(true);
    expect(eulerCharacteristic(mesh.indices)).toBe(0);
    expect(await manifoldCheck(mesh)).toMatchObject({ status: 'NoError', genus: 1 });
  });

  it("dual contouring puts a box's corners within 0.01 cell; marching cubes cuts them", async () => {
    const doc = single('sdf.box', { size: [0.8, 0.5, 0.3] });
    const errors: Record<string, number> = {};
    for (const method of ['dual-contouring', 'marching-cubes'] as const) {
      const { mesh, stats } = await meshDocument(doc, { resolution: 32, method, colors: false });
      let worst = 0;
      for (const c of [-1, 1].flatMap((x) => [-1, 1].flatMap((y) => [-1, 1].map((z) => [0.8 * x, 0.5 * y, 0.3 * z])))) {
        let near = Infinity;
        for (let v = 0; v < mesh.positions.length; v += 3)
          near = Math.min(
            near,
            Math.hypot(mesh.positions[v] - c[0], mesh.positions[v + 1] - c[1], mesh.positions[v + 2] - c[2]),
          );
        worst = Math.max(worst, near);
      }
      errors[method] = worst / cellOf(stats, 32);
    }
    // Measured: DC 2.7e-7 cell, MC 0.85 cell.
    expect(errors['dual-contouring']).toBeLessThan(0.01);
    expect(errors['marching-cubes']).toBeGreaterThan(0.1);
  });

  it('a box given as bounds cuts the shape and closes the cut with flat caps', async () => {
    const doc = single('sdf.sphere', { radius: 1 });
    const { mesh, stats } = await meshDocument(doc, {
      resolution: 48,
      bounds: { min: [-2, -2, -2], max: [2, 2, 0] },
      colors: false,
    });
    expect(stats.closed).toBe(true);
    const { volume } = volumeAndArea(mesh.positions, mesh.indices);
    // A half ball: (2/3) pi.
    expect(Math.abs(volume / ((2 / 3) * Math.PI) - 1)).toBeLessThan(0.01);
    let top = -Infinity;
    for (let v = 2; v < mesh.positions.length; v += 3) top = Math.max(top, mesh.positions[v]);
    expect(top).toBeCloseTo(0, 5);
  });
});

describe('meshDocument: presets', () => {
  // Every bounded preset (paper-round-boxes is an infinite repetition) at a modest resolution.
  // The Sierpinski preset's 8 iterations leave tetrahedra of 0.008, far below a cell at 40: 3 here.
  const names = [
    'csg-showcase',
    'paper-menger',
    'paper-u-shape',
    'paper-knot',
    'mandelbulb',
    'mandelbox',
    'julia',
    'sierpinski',
  ];
  for (const name of names) {
    it(`${name}: a closed 2-manifold whose vertices lie within 0.1 cell of the surface`, async () => {
      const doc = name === 'sierpinski' ? withParam(preset(name), 'fractal.sierpinski', 'iterations', 3) : preset(name);
      const resolution = 40;
      const { mesh, stats } = await meshDocument(doc, { resolution });
      expect(stats.triangles).toBeGreaterThan(500);
      expect(stats.closed).toBe(true);
      const m = await manifoldCheck(mesh);
      expect(m.status).toBe('NoError');
      // manifold-3d drops the zero-area triangles where two cells put their vertices on one sharp
      // corner lying on the face between them (a Menger cube's corner on a grid plane): a few percent.
      expect(m.triangles).toBeGreaterThan(0.9 * stats.triangles);
      expect(worstDistance(doc, mesh, cellOf(stats, resolution))).toBeLessThan(0.1);
      expect(mesh.colors!.length).toBe(mesh.positions.length);
      // Triangle pairs passing through each other, before untangle: csg-showcase 0, Menger 256,
      // Mandelbulb 40, Sierpinski 38, the rest 0; after untangle Menger 20, Mandelbulb 16, which
      // refine (cell-local triangles) takes to none.
      expect(crossingPairs(mesh, cellOf(stats, resolution))).toBe(0);
    });
  }

  it('sierpinski with its 8 iterations at 40: no surface is found, and the error says to raise the resolution', async () => {
    await expect(meshDocument(preset('sierpinski'), { resolution: 40 })).rejects.toMatchObject({
      code: 'resolution',
      message: expect.stringMatching(/No surface was found at resolution 40 .*Raise the resolution/),
    });
  });

  // Before untangle dual contouring folded 24 pairs of triangles through each other on csg-showcase at 96.
  it('no triangles pass through each other: csg-showcase at 64 and 96 (DC) and at 40 (MC)', async () => {
    for (const [resolution, method] of [
      [64, 'dual-contouring'],
      [96, 'dual-contouring'],
      [40, 'marching-cubes'],
    ] as const) {
      const { mesh, stats } = await meshDocument(preset('csg-showcase'), { resolution, method, colors: false });
      expect([resolution, method, crossingPairs(mesh, cellOf(stats, resolution))]).toEqual([resolution, method, 0]);
      expect([resolution, method, stats.closed]).toEqual([resolution, method, true]);
    }
  });

  // Fanned from a crossing, a loop holding both segments of one face drew a diagonal between that
  // face's crossings, which the neighbour across the face drew too: 4 edges in four triangles at 40.
  it('marching cubes on csg-showcase at 40, 47 and 64: closed, accepted by manifold-3d, within 0.1 cell', async () => {
    const doc = preset('csg-showcase');
    for (const resolution of [40, 47, 64]) {
      const { mesh, stats } = await meshDocument(doc, { resolution, method: 'marching-cubes', colors: false });
      expect([resolution, stats.closed, (await manifoldCheck(mesh)).status]).toEqual([resolution, true, 'NoError']);
      expect(worstDistance(doc, mesh, cellOf(stats, resolution))).toBeLessThan(0.1);
    }
  });

  it("csg-showcase: vertex colours are the scene's materials", async () => {
    const doc = preset('csg-showcase');
    const { mesh } = await meshDocument(doc, { resolution: 32 });
    const distinct = new Set<string>();
    for (let v = 0; v < mesh.colors!.length; v += 3)
      distinct.add(Array.from(mesh.colors!.subarray(v, v + 3), (c) => c.toFixed(2)).join());
    expect(distinct.size).toBeGreaterThan(2);
  });
});

describe('meshDocument: refusals', () => {
  const sphere = single('sdf.sphere', { radius: 1 });
  it('a scene that fails validation: invalid, naming the problem', async () => {
    const broken = { ...sphere, nodes: sphere.nodes.map((n) => (n.id === 's' ? { ...n, kind: 'sdf.nope' } : n)) };
    await expect(meshDocument(broken)).rejects.toMatchObject({
      code: 'invalid',
      message: expect.stringContaining('sdf.nope'),
    });
  });
  it('an unbounded scene: unbounded, saying to give bounds', async () => {
    await expect(meshDocument(preset('paper-round-boxes'))).rejects.toMatchObject({
      code: 'unbounded',
      message: expect.stringContaining('--bounds X0,Y0,Z0:X1,Y1,Z1'),
    });
    // With bounds it meshes: the repetition cut by the box, closed.
    const { stats } = await meshDocument(preset('paper-round-boxes'), {
      resolution: 32,
      bounds: { min: [-2, -0.5, -2], max: [2, 1.5, 2] },
    });
    expect(stats.closed).toBe(true);
  });
  it('resolutions 0, 100000 and 12.5: resolution, giving the range', async () => {
    for (const resolution of [0, 100000, 12.5])
      await expect(meshDocument(sphere, { resolution })).rejects.toMatchObject({
        code: 'resolution',
        message: expect.stringContaining('from 4 to 2048'),
      });
  });
  it('a box of zero size: bounds', async () => {
    await expect(meshDocument(sphere, { bounds: { min: [0, 0, 0], max: [1, 0, 1] } })).rejects.toMatchObject({
      code: 'bounds',
      message: expect.stringContaining('0,0,0:1,0,1'),
    });
  });
  it('an aborted signal: cancelled, and progress ran from 0 towards 1 before', async () => {
    const ac = new AbortController();
    const seen: number[] = [];
    const run = meshDocument(sphere, {
      resolution: 128,
      signal: ac.signal,
      onProgress: (f) => {
        seen.push(f);
        if (f > 0.2) ac.abort();
      },
    });
    await expect(run).rejects.toMatchObject({ code: 'cancelled' });
    expect(seen[0]).toBe(0);
    expect(Math.max(...seen)).toBeLessThan(0.7);
  });
});
