import { expect, test, type Page } from '@playwright/test';
import { createSceneField, sampleDocument } from '@sdfgraph/compiler';
import { getPreset } from '@sdfgraph/presets';
import { installMeshPage, meshOnPage, type MeshPageReply } from '../../packages/cli/src/gpuMesh/run';

/**
 * The GPU path of mesh export end to end (packages/cli/src/gpuMesh: meshDocument with the renderer's
 * GPU sampler in Chromium's WebGL2): the mesh is closed, its triangle count matches the CPU path's in
 * the same page, and every vertex lies within 0.1 cell of the surface by the CPU field.
 */

let page: Page;
test.beforeAll(async ({ browser }) => {
  page = await browser.newPage();
  await installMeshPage(page as never);
});
test.afterAll(() => page.close());

type Ok = Extract<MeshPageReply, { ok: true }>;

/** Vertex positions of a binary STL. */
function stlVertices(base64: string): [number, number, number][] {
  const b = Buffer.from(base64, 'base64');
  const n = b.readUInt32LE(80);
  const out: [number, number, number][] = [];
  for (let i = 0; i < n; i++)
    for (let v = 0; v < 3; v++) {
      const o = 84 + 50 * i + 12 + 12 * v;
      out.push([b.readFloatLE(o), b.readFloatLE(o + 4), b.readFloatLE(o + 8)]);
    }
  return out;
}

for (const [name, doc] of [
  ['sphere and box (union)', sampleDocument('op.union', 0)],
  ['csg-showcase', getPreset('csg-showcase')!.document],
] as const) {
  test(`${name} at resolution 24: closed, as many triangles as the CPU path, vertices on the surface`, async () => {
    const gpu = (await meshOnPage(page as never, {
      doc,
      options: { resolution: 24 },
      sampler: 'gpu',
      format: 'stl',
    })) as Ok;
    const cpu = (await meshOnPage(page as never, { doc, options: { resolution: 24 }, sampler: 'cpu' })) as Ok;
    expect(gpu.ok && cpu.ok).toBe(true);
    expect(gpu.stats.closed).toBe(true);
    expect(gpu.draws).toBeGreaterThan(0);
    // Float32 distances may flip the sign of a grid value within ~1e-7 of zero; none does here.
    expect(gpu.stats.triangles).toBe(cpu.stats.triangles);
    const field = createSceneField(doc, 0, { objectsOnly: true });
    if (!field.ok) throw new Error('field');
    const b = gpu.stats.bounds;
    const step = Math.max(b.max[0] - b.min[0], b.max[1] - b.min[1], b.max[2] - b.min[2]) / 24;
    const worst = Math.max(...stlVertices(gpu.bytes!).map((p) => Math.abs(field.value.distance(p[0], p[1], p[2]))));
    expect(worst / step).toBeLessThan(0.1);
  });
}

test('an unbounded scene is refused with the message that says to give bounds', async () => {
  const res = await meshOnPage(page as never, {
    doc: sampleDocument('sdf.plane', 0),
    options: { resolution: 16 },
    sampler: 'gpu',
  });
  expect(res).toMatchObject({ ok: false, code: 'unbounded' });
  expect((res as { message: string }).message).toMatch(/--bounds/);
});
