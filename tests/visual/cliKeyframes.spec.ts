import { execFile } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { decodePng, expect, test } from '../support/renderHarness';

/** `sdfgraph render --time T` renders the scene as its keyframes have it at T (the real CLI process). */

const CLI = 'packages/cli/bin/sdfgraph.js';

/** A sphere whose radius goes from 0.4 to 1.2 over 2 s, seen from the front. */
const scene = {
  format: 'sdfgraph',
  version: 2,
  nodes: [
    { id: 'ball', kind: 'sdf.sphere', params: { radius: 0.3 }, position: { x: 0, y: 0 } },
    { id: 'out', kind: 'scene.output', params: {}, position: { x: 200, y: 0 } },
  ],
  edges: [{ from: { node: 'ball', port: 'out' }, to: { node: 'out', port: 'shape' } }],
  output: 'out',
  camera: { eye: [0, 0, 4], target: [0, 0, 0], fov: 45 },
  animation: {
    duration: 2,
    tracks: [
      {
        target: { node: 'ball', param: 'radius' },
        keys: [
          { t: 0, value: 0.4 },
          { t: 2, value: 1.2 },
        ],
      },
    ],
  },
};

function render(file: string, out: string, time: string): Promise<{ code: number; stderr: string }> {
  return new Promise((resolve) => {
    const args = [CLI, 'render', file, '-o', out, '--size', '96x64', '--time', time];
    execFile(process.execPath, args, { timeout: 90_000 }, (err, _stdout, stderr) =>
      resolve({ code: err ? Number((err as { code?: unknown }).code ?? -1) : 0, stderr }),
    );
  });
}

let dir = '';
test.beforeAll(() => {
  dir = mkdtempSync(join(tmpdir(), 'sdfgraph-keys-'));
});
test.afterAll(() => rmSync(dir, { recursive: true, force: true }));

test('render --time draws the keyframed value at that time: the same image as the scene with that value', async ({
  harness,
}) => {
  const file = join(dir, 'growing.sdfgraph.json');
  writeFileSync(file, JSON.stringify(scene));
  const at1 = join(dir, 'at1.png');
  expect(await render(file, at1, '1')).toEqual({ code: 0, stderr: '' });
  const png = decodePng(readFileSync(at1));
  /** The largest byte difference from the harness's image of the scene without animation, at this radius. */
  const worst = async (radius: number) => {
    const nodes = [{ ...scene.nodes[0], params: { radius } }, scene.nodes[1]];
    const page = await harness.render({ doc: { ...scene, animation: undefined, nodes }, size: [96, 64], time: 1 });
    let w = 0;
    for (let i = 0; i < png.data.length; i++) w = Math.max(w, Math.abs(png.data[i] - page.data[i]));
    return w;
  };
  // At 1 s the radius is halfway, 0.8; the param's own value (0.3) is what the file shows without keyframes.
  expect(await worst(0.8), 'largest byte difference from the scene with radius 0.8').toBeLessThanOrEqual(1);
  expect(await worst(0.3), 'largest byte difference from the unanimated scene').toBeGreaterThan(100);
});
