import { expect, test } from '@playwright/test';
import { compileGraph, createEvaluator, KINDS, sampleDocument } from '@sdfgraph/compiler';
import type { SceneDocument, Vec3 } from '@sdfgraph/graph';
import { PRESETS } from '@sdfgraph/presets';
import { agrees, evaluateOnGpu, MATERIAL_CHANNELS, type GpuCase, type MaterialChannel } from '../support/gpuEval';

/** Deterministic points: a jittered grid in a cube of half-size `r` around `c`, plus points near the origin. */
function points(count: number, seed: number, r = 2.5, c: Vec3 = [0, 0, 0]): Vec3[] {
  let s = seed >>> 0 || 1;
  const rnd = () => ((s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 2 ** 32) * 2 - 1;
  return Array.from({ length: count }, () => [c[0] + rnd() * r, c[1] + rnd() * r, c[2] + rnd() * r] as Vec3);
}

function caseFor(
  name: string,
  doc: SceneDocument,
  pts: Vec3[],
  time = 0.75,
  channel: MaterialChannel = 'color',
): { gpu: GpuCase; cpu: [number, number, number, number][] } {
  const fields = MATERIAL_CHANNELS[channel].cpu;
  const r = compileGraph(doc, { target: 'snippet' });
  if (!r.ok) throw new Error(`${name}: ${JSON.stringify(r.diagnostics)}`);
  const packed = r.packUniforms(doc, time);
  const ev = createEvaluator(doc, time);
  if (!ev.ok) throw new Error(`${name}: evaluator failed`);
  const cpu = pts.map((p) => {
    const s = ev.value.sample(p);
    return [s.d, s.material[fields[0]], s.material[fields[1]], s.material[fields[2]]] as [
      number,
      number,
      number,
      number,
    ];
  });
  return {
    gpu: {
      name,
      sceneCode: r.sceneCode,
      params: [...packed.params],
      bounds: [...packed.bounds],
      paramVec4Count: r.paramVec4Count,
      boundVec4Count: r.boundVec4Count,
      time,
      points: pts,
      channel,
    },
    cpu,
  };
}

async function compare(page: import('@playwright/test').Page, cases: ReturnType<typeof caseFor>[]) {
  const results = await evaluateOnGpu(
    page,
    cases.map((c) => c.gpu),
  );
  const problems: string[] = [];
  results.forEach((res, i) => {
    if ('error' in res) return problems.push(`${res.name}: GPU compile failed: ${res.error}`);
    res.values.forEach((g, j) => {
      const c = cases[i].cpu[j];
      const p = cases[i].gpu.points[j];
      if (!agrees(g[0], c[0]))
        problems.push(`${res.name} at ${p.map((x) => x.toFixed(3))}: GPU ${g[0]} vs CPU ${c[0]}`);
      // Material agrees wherever the distance is not at a blend boundary.
      else if (Math.abs(c[0]) < 1e9 && g.slice(1).some((v, k) => Math.abs(v - c[k + 1]) > 2e-3))
        problems.push(`${res.name} material at ${p}: GPU ${g.slice(1)} vs CPU ${c.slice(1)}`);
    });
  });
  return problems;
}

test.describe('CPU evaluator agrees with real GLSL (Chromium WebGL2, float32)', () => {
  test('every catalog kind, default and varied params', async ({ page }) => {
    const cases = KINDS.flatMap((k, i) =>
      [0, 1].map((v) => caseFor(`${k.id}#${v}`, sampleDocument(k.id, v as 0 | 1), points(48, 1000 + i * 7 + v))),
    );
    const problems = await compare(page, cases);
    expect(problems.slice(0, 40)).toEqual([]);
  });

  test('material roughness, metalness, reflectivity and emission, blended by every combine', async ({ page }) => {
    // sampleDocument puts a matte red and a glossy, metallic, glowing blue material on a combine's inputs.
    const combines = KINDS.filter((k) => k.role === 'combine');
    const cases = combines.flatMap((k, i) =>
      (['surface', 'emission'] as const).map((channel) =>
        caseFor(`${k.id} ${channel}`, sampleDocument(k.id, 0), points(48, 500 + i, 1.5), 0.75, channel),
      ),
    );
    const problems = await compare(page, cases);
    expect(problems.slice(0, 40)).toEqual([]);
  });

  test('every preset', async ({ page }) => {
    const cases = PRESETS.map((p, i) =>
      caseFor(p.id, p.document, points(96, 77 + i, 3, p.document.camera?.target ?? [0, 0, 0])),
    );
    const problems = await compare(page, cases);
    expect(problems.slice(0, 40)).toEqual([]);
  });
});
