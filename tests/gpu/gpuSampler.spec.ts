import { expect, test, type Page } from '@playwright/test';
import { createEvaluator, sampleDocument } from '@sdfgraph/compiler';
import type { SceneDocument } from '@sdfgraph/graph';
import { getPreset } from '@sdfgraph/presets';
import { installHarness } from '../../packages/cli/src/headless';
import { agrees } from '../support/gpuEval';

type Vec3 = [number, number, number];

interface Grid {
  origin: Vec3;
  step: number;
  n: Vec3;
}

/** The GPU mesh sampler (packages/renderer/src/mesh/gpuSampler.ts) run in the render page. */
async function gpuSample(
  page: Page,
  doc: SceneDocument,
  grid: Grid,
  field: { time: number; objectsOnly: boolean },
  samplesPerDraw?: number,
) {
  return page.evaluate(
    ({ doc, grid, field, samplesPerDraw }) => {
      const { renderer } = (window as unknown as { sdfgraph: { renderer: typeof import('@sdfgraph/renderer') } })
        .sdfgraph;
      const sampler = renderer.createGpuSampler(doc, { samplesPerDraw }, field);
      const out = new Float32Array(grid.n[0] * grid.n[1] * grid.n[2]);
      sampler.sample(grid.origin, grid.step, grid.n, out);
      const draws = sampler.draws;
      sampler.dispose();
      return { values: Array.from(out), draws };
    },
    { doc, grid, field, samplesPerDraw },
  );
}

/** The CPU evaluator's distances on the same grid, x fastest. */
function cpuSample(doc: SceneDocument, grid: Grid, time: number): number[] {
  const ev = createEvaluator(doc, time);
  if (!ev.ok) throw new Error(JSON.stringify(ev.diagnostics));
  const out: number[] = [];
  const [nx, ny, nz] = grid.n;
  for (let k = 0; k < nz; k++)
    for (let j = 0; j < ny; j++)
      for (let i = 0; i < nx; i++)
        out.push(
          ev.value.distance([
            grid.origin[0] + grid.step * i,
            grid.origin[1] + grid.step * j,
            grid.origin[2] + grid.step * k,
          ]),
        );
  return out;
}

/** The document without its ground plane: the edge from the plane's branch into the root union removed. */
function withoutGround(doc: SceneDocument, branch: string): SceneDocument {
  return { ...doc, edges: doc.edges.filter((e) => e.from.node !== branch) };
}

function mismatches(gpu: number[], cpu: number[], grid: Grid): string[] {
  const [nx, ny] = grid.n;
  const bad: string[] = [];
  gpu.forEach((g, idx) => {
    if (!agrees(g, cpu[idx]))
      bad.push(
        `(${idx % nx}, ${Math.floor(idx / nx) % ny}, ${Math.floor(idx / (nx * ny))}): GPU ${g} vs CPU ${cpu[idx]}`,
      );
  });
  return bad;
}

const preset = (id: string) => getPreset(id)!.document;

test.describe('GPU mesh sampler agrees with the CPU evaluator (Chromium WebGL2, float32)', () => {
  let page: Page;
  test.beforeAll(async ({ browser }) => {
    page = await browser.newPage();
    await installHarness(page as never);
  });
  test.afterAll(() => page.close());

  // nx of 13 (not a multiple of the 4 lanes) takes the scratch path; 16 the direct readback.
  const cases: {
    name: string;
    doc: () => SceneDocument;
    cpuDoc?: () => SceneDocument;
    grid: Grid;
    time?: number;
    objectsOnly?: boolean;
  }[] = [
    {
      name: 'box (sample document)',
      doc: () => sampleDocument('sdf.box', 1),
      grid: { origin: [-1.5, -1.3, -1.1], step: 0.23, n: [13, 12, 11] },
    },
    {
      name: 'csg-showcase, whole scene',
      doc: () => preset('csg-showcase'),
      grid: { origin: [-2.5, -0.4, -2.5], step: 0.31, n: [16, 9, 17] },
      objectsOnly: false,
    },
    {
      name: 'paper-menger, objects only',
      doc: () => preset('paper-menger'),
      cpuDoc: () => withoutGround(preset('paper-menger'), 'material2'),
      grid: { origin: [-1.2, -0.1, -1.2], step: 0.11, n: [22, 21, 7] },
      objectsOnly: true,
    },
    {
      name: 'repeat with time',
      doc: () => sampleDocument('domain.repeat', 1),
      grid: { origin: [-3, -3, -3], step: 0.5, n: [13, 13, 13] },
      time: 0.75,
    },
  ];
  for (const c of cases) {
    test(c.name, async () => {
      const time = c.time ?? 0;
      const gpu = await gpuSample(page, c.doc(), c.grid, { time, objectsOnly: c.objectsOnly ?? true });
      const cpu = cpuSample((c.cpuDoc ?? c.doc)(), c.grid, time);
      expect(gpu.values.length).toBe(cpu.length);
      expect(mismatches(gpu.values, cpu, c.grid).slice(0, 10)).toEqual([]);
      // The grid straddles the surface: both signs occur, so a constant field could not pass.
      expect(cpu.some((d) => d < 0) && cpu.some((d) => d > 0)).toBe(true);
    });
  }

  test('scattered points (samplePoints), more than one texture row and one draw', async () => {
    const doc = preset('csg-showcase');
    const count = 5000;
    const pts = Array.from(
      { length: count },
      (_, i) => [Math.sin(i * 1.7) * 2.4, 0.2 + Math.abs(Math.sin(i * 0.37)) * 1.8, Math.cos(i * 2.3) * 2.4] as Vec3,
    );
    const res = await page.evaluate(
      ({ doc, flat }) => {
        const { renderer } = (window as unknown as { sdfgraph: { renderer: typeof import('@sdfgraph/renderer') } })
          .sdfgraph;
        // 4096 samples a draw: 5000 points take two draws of 2048-point rows.
        const sampler = renderer.createGpuSampler(doc, { samplesPerDraw: 4096 }, { objectsOnly: false });
        const out = new Float64Array(flat.length / 3);
        sampler.samplePoints(new Float64Array(flat), out);
        const draws = sampler.draws;
        sampler.dispose();
        return { values: Array.from(out), draws };
      },
      { doc, flat: pts.flat() },
    );
    const ev = createEvaluator(doc, 0);
    if (!ev.ok) throw new Error('evaluator');
    // Points are float32 on the GPU: compare with the CPU at the same rounded points.
    const f = Math.fround;
    const bad = pts
      .map((p, i) => [i, res.values[i], ev.value.distance([f(p[0]), f(p[1]), f(p[2])])] as const)
      .filter(([, g, c]) => !agrees(g, c));
    expect(res.draws).toBe(2);
    expect(bad.slice(0, 10)).toEqual([]);
    expect(res.values.some((d) => d < 0) && res.values.some((d) => d > 0)).toBe(true);
  });

  test('a grid split over several draws matches one draw', async () => {
    const grid: Grid = { origin: [-1.2, -0.1, -1.2], step: 0.1, n: [24, 20, 25] };
    const one = await gpuSample(page, preset('paper-menger'), grid, { time: 0, objectsOnly: true });
    // 24 x 20 = 480 samples a slice: a budget of 480 is one slice a draw.
    const split = await gpuSample(page, preset('paper-menger'), grid, { time: 0, objectsOnly: true }, 480);
    expect(one.draws).toBe(1);
    expect(split.draws).toBe(25);
    expect(split.values).toEqual(one.values);
  });
});
