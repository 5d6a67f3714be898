import type { SceneDocument } from '@sdfgraph/graph';
import type { ShaderProblem } from '@sdfgraph/renderer';
import { expect, test, type RenderHarness } from '../support/renderHarness';
import { stageDoc } from './stage';

/** The renderer across events: losing the WebGL context, and a shader the driver rejects. */

const SIZE: [number, number] = [200, 150];

/** The page's renderer, as the harness exposes it (window.sdfgraph.current()). */
type PageRenderer = {
  gl: WebGLRenderingContext;
  render(): boolean;
  setCamera(c: object): void;
  readPixels(): { data: Uint8Array };
  on(name: string, fn: () => void): () => void;
  setScene(result: unknown, doc: unknown): boolean;
  lastError: { kind: string; problems: ShaderProblem[] } | null;
  stats: { compiles: number };
};
type PageWindow = { sdfgraph: { current(): PageRenderer; compiler: Record<string, (...args: unknown[]) => unknown> } };

/** The canvas as it is now, read back without drawing (base64 RGBA). */
async function canvasNow(harness: RenderHarness): Promise<Buffer> {
  const b64 = await harness.page.evaluate(() => {
    const px = (window as unknown as PageWindow).sdfgraph.current().readPixels().data;
    let s = '';
    for (let i = 0; i < px.length; i += 0x8000) s += String.fromCharCode(...px.subarray(i, i + 0x8000));
    return btoa(s);
  });
  return Buffer.from(b64, 'base64');
}

test('after losing and restoring the WebGL context the renderer draws the identical image', async ({ harness }) => {
  const req = { doc: stageDoc(), size: SIZE, time: 0 };
  const before = await harness.render(req);
  const compilesBefore = before.res.stats.compiles;
  const events = await harness.page.evaluate(async () => {
    const r = (window as unknown as PageWindow).sdfgraph.current();
    const ext = r.gl.getExtension('WEBGL_lose_context');
    if (!ext) return ['no WEBGL_lose_context'];
    const seen: string[] = [];
    // Either event within 10 s, or a note that it never came (rather than a hung test).
    const event = (name: string) =>
      Promise.race([
        new Promise<string>((res) => r.on(name, () => res(name))),
        new Promise<string>((res) => setTimeout(() => res(`no ${name}`), 10_000)),
      ]);
    const lost = event('contextlost');
    ext.loseContext();
    seen.push(await lost);
    seen.push(`render while lost: ${r.render()}`);
    // restoreContext is only honoured once the lost event has been dispatched completely.
    await new Promise((res) => setTimeout(res, 0));
    const restored = event('contextrestored');
    ext.restoreContext();
    seen.push(await restored);
    return seen;
  });
  expect(events).toEqual(['contextlost', 'render while lost: false', 'contextrestored']);
  // The renderer redraws on restore by itself: the canvas already shows the scene again.
  expect((await canvasNow(harness)).equals(Buffer.from(before.data)), 'canvas right after restore').toBe(true);
  // And the next render (same scene, so no new setScene) is byte-identical too.
  const after = await harness.render(req);
  expect(after.res.compiled).toBe(false);
  expect(after.res.stats.compiles, 'the program was rebuilt once on restore').toBe(compilesBefore + 1);
  expect(Buffer.from(after.data).equals(Buffer.from(before.data))).toBe(true);
});

test('a shader the driver rejects keeps the last good image and names the node', async ({ harness }) => {
  const doc = stageDoc();
  const good = await harness.render({ doc, size: SIZE, time: 0 });
  // Compile the document in the page, then break the GLSL line generated for node "sphere" (an
  // undeclared function) and hand the result to the renderer, as a broken kind definition would.
  const outcome = await harness.page.evaluate((doc: SceneDocument) => {
    const w = window as unknown as PageWindow;
    const c = w.sdfgraph.compiler as unknown as {
      compileGraph(
        d: unknown,
        o: object,
      ): {
        ok: boolean;
        sceneCode: string;
        lineMap: (string | null)[];
        paramVec4Count: number;
        boundVec4Count: number;
        bounded: boolean;
      };
      assembleShader(code: string, info: object, target: string, features: object): unknown;
      DEFAULT_FEATURES: object;
    };
    const result = c.compileGraph(doc, { target: 'webgl2' });
    const lines = result.sceneCode.split('\n');
    const index = lines.findIndex((l, i) => result.lineMap[i] === 'sphere' && l.includes('sdSphere('));
    if (index < 0) return { error: 'no line for node sphere' };
    lines[index] = lines[index].replace('sdSphere(', 'sdSphereMissing(');
    const sceneCode = lines.join('\n');
    const broken = {
      ...result,
      sceneCode,
      assemble: (target: string, features: object) =>
        c.assembleShader(sceneCode, result, target, { ...c.DEFAULT_FEATURES, ...features }),
    };
    const r = w.sdfgraph.current();
    const errors: string[] = [];
    const off = r.on('error', () => errors.push('error event'));
    const accepted = r.setScene(broken, doc);
    off();
    // Something to draw (the old program, if it is still there).
    r.setCamera({});
    const drew = r.render();
    return { accepted, drew, brokenLine: index + 1, events: errors, report: r.lastError };
  }, doc);
  if ('error' in outcome) throw new Error(outcome.error);
  expect(outcome.accepted).toBe(false);
  expect(outcome.events).toEqual(['error event']);
  expect(outcome.report?.kind).toBe('driver');
  const problem = outcome.report!.problems.find((p) => p.nodeId !== null);
  expect(problem, JSON.stringify(outcome.report)).toBeDefined();
  expect(problem!.nodeId).toBe('sphere');
  expect(problem!.sceneLine).toBe(outcome.brokenLine);
  expect(problem!.message).toMatch(/sdSphereMissing/);
  // The previous program still draws: the same pixels as before the failed compile.
  expect(outcome.drew).toBe(true);
  expect((await canvasNow(harness)).equals(Buffer.from(good.data))).toBe(true);
});

test('hand-written scene code that fails to compile is reported with its line and keeps the image', async ({
  harness,
}) => {
  const good = await harness.render({ doc: stageDoc(), size: SIZE, time: 0 });
  const sceneCode = [
    'uniform vec4 sg_P[1];',
    'uniform vec4 sg_B[1];',
    'uniform float sg_time;',
    'float sdScene(vec3 p) {',
    '  return length(p) - 1.0 +;',
    '}',
    'struct SgMaterial { vec3 color; float reflectivity; float roughness; float metalness; vec3 emission; };',
    'SgMaterial sceneMaterial(vec3 p) { return SgMaterial(vec3(0.8), 0.0, 0.5, 0.0, vec3(0.0)); }',
  ].join('\n');
  const res = await harness.request({
    scene: { sceneCode, paramVec4Count: 1, boundVec4Count: 1, bounded: false },
    size: SIZE,
    time: 0,
  });
  expect(res.ok).toBe(false);
  if (res.ok) return;
  expect(res.stage).toBe('shader');
  expect(res.problems.map((p) => p.sceneLine)).toContain(5);
  // Hand-written code has no nodes.
  expect(res.problems.every((p) => p.nodeId === null)).toBe(true);
  expect((await canvasNow(harness)).equals(Buffer.from(good.data)), 'last good image kept').toBe(true);
  // The harness forgets the failed scene: the good one renders again, identically.
  const again = await harness.render({ doc: stageDoc(), size: SIZE, time: 0 });
  expect(Buffer.from(again.data).equals(Buffer.from(good.data))).toBe(true);
});
