import { execFile } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { decodePng, expect, luma, rgb, test } from '../support/renderHarness';

/** `sdfgraph render` end to end: the real CLI process, its own headless Chromium, the PNG it writes. */

const CLI = 'packages/cli/bin/sdfgraph.js';
const SCENE = 'packages/presets/scenes/paper-round-boxes.sdfgraph.json';

function sdfgraph(args: string[]): Promise<{ code: number; stdout: string; stderr: string }> {
  return new Promise((resolve) => {
    execFile(process.execPath, [CLI, ...args], { timeout: 90_000 }, (err, stdout, stderr) => {
      const code = err
        ? typeof (err as { code?: unknown }).code === 'number'
          ? (err as { code: number }).code
          : -1
        : 0;
      resolve({ code, stdout, stderr });
    });
  });
}

/** A JavaScript stack trace line ("    at fn (file.js:1:2)"). */
const STACK = /^\s+at .*:\d+:\d+\)?$/m;

let dir = '';
test.beforeAll(() => {
  dir = mkdtempSync(join(tmpdir(), 'sdfgraph-cli-'));
});
test.afterAll(() => rmSync(dir, { recursive: true, force: true }));

test("render writes a PNG of the requested size that is the renderer's image of the scene", async ({ harness }) => {
  const out = join(dir, 'boxes.png');
  const r = await sdfgraph(['render', SCENE, '-o', out, '--size', '200x160']);
  expect(r.stderr).toBe('');
  expect(r.code).toBe(0);
  expect(r.stdout).toMatch(/^wrote .*boxes\.png \(200x160, webgl2, 1 sample, \d+ ms\)\n$/);
  const png = decodePng(readFileSync(out));
  expect([png.width, png.height]).toEqual([200, 160]);
  // The same document through the test page's harness: the CLI adds nothing and loses nothing.
  const doc = JSON.parse(readFileSync(SCENE, 'utf8'));
  const page = await harness.render({ doc, size: [200, 160], time: 0 });
  let worst = 0;
  for (let i = 0; i < png.data.length; i++) worst = Math.max(worst, Math.abs(png.data[i] - page.data[i]));
  expect(worst, 'largest byte difference from the in-page render').toBeLessThanOrEqual(1);
  // Real structure: the field of orange boxes in the lower half, the fogged grey-blue distance on top.
  const rows = (y0: number, y1: number) => {
    const px: [number, number][] = [];
    for (let y = y0; y < y1; y++) for (let x = 0; x < 200; x++) px.push([x, y]);
    return px;
  };
  const orange = rows(100, 160).filter(([x, y]) => {
    const [cr, cg, cb] = rgb(png, x, y);
    return cr > cg + 30 && cg > cb + 10;
  });
  expect(orange.length / (60 * 200)).toBeGreaterThan(0.3);
  const top = rows(0, 8);
  const topLuma = top.map(([x, y]) => luma(png, x, y));
  const topMean = topLuma.reduce((a, b) => a + b, 0) / topLuma.length;
  expect(Math.max(...topLuma) - Math.min(...topLuma), 'the fogged far rows are nearly uniform').toBeLessThan(25);
  expect(
    top.every(([x, y]) => rgb(png, x, y)[2] >= rgb(png, x, y)[0]),
    'and bluish like the fog colour',
  ).toBe(true);
  const bottomLuma = rows(150, 160).map(([x, y]) => luma(png, x, y));
  expect(Math.max(...bottomLuma) - Math.min(...bottomLuma), 'near boxes and ground differ').toBeGreaterThan(60);
  expect(topMean).toBeGreaterThan(40);
});

test('bad files and bad flags are one-line user errors naming the problem, exit 1, no stack trace', async () => {
  const notScene = join(dir, 'not-a-scene.json');
  writeFileSync(notScene, JSON.stringify({ hello: 'world' }));
  const out = join(dir, 'never.png');
  // Every case at once: each is a separate node process, most of whose time is start-up.
  const cases: [string[], RegExp][] = [
    [['render', join(dir, 'nope.sdfgraph.json'), '-o', out], /cannot read .*nope\.sdfgraph\.json: no such file/],
    [['render', notScene, '-o', out], /not-a-scene\.json is not a valid scene:\n.*"format" field must be "sdfgraph"/],
    [['render', SCENE, '-o', out, '--size', '0x160'], /--size must be WIDTHxHEIGHT .*\(got "0x160"\)/],
    [
      ['render', SCENE, '-o', out, '--mode', 'fancy'],
      /--mode must be one of color, depth, steps, normals, quality \(got "fancy"\)/,
    ],
    [['render', SCENE, '-o', out, '--set', 'fogginess=1'], /--set fogginess=1: unknown option "fogginess"/],
  ];
  const unknownFlag = ['render', SCENE, '-o', out, '--fast'];
  const [unknown, ...results] = await Promise.all([sdfgraph(unknownFlag), ...cases.map(([args]) => sdfgraph(args))]);
  results.forEach((r, i) => {
    const what = cases[i][0].slice(1).join(' ');
    expect(r.code, `${what}: ${r.stderr}`).toBe(1);
    expect(r.stdout, what).toBe('');
    expect(r.stderr, what).toMatch(/^sdfgraph: /);
    expect(r.stderr, what).toMatch(cases[i][1]);
    expect(r.stderr, what).not.toMatch(STACK);
  });
  // An option commander does not know is a usage error: a message naming it, never a stack.
  expect(unknown.code).not.toBe(0);
  expect(unknown.stderr).toContain("unknown option '--fast'");
  expect(unknown.stderr).not.toMatch(STACK);
});
