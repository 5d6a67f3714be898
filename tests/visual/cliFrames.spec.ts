import { execFile } from 'node:child_process';
import { existsSync, mkdtempSync, readdirSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { decodePng, expect, test } from '../support/renderHarness';
import { objectCentre, videoFacts } from '../support/video';

/**
 * `sdfgraph render --frames`: the real CLI renders an animation to PNG frames and to a WebM, through
 * the same export loop as the editor. The scene's sphere is keyframed from x = -1.2 at 0 s to x = 1.2
 * at 2 s, and a Time node (speed 0.5) lifts it from y = 0 to y = 1.
 */

const CLI = 'packages/cli/bin/sdfgraph.js';
const SCENE = 'tests/fixtures/video/sliding-sphere.sdfgraph.json';

function sdfgraph(args: string[]): Promise<{ code: number; stdout: string; stderr: string }> {
  return new Promise((resolve) => {
    execFile(process.execPath, [CLI, ...args], { timeout: 90_000 }, (err, stdout, stderr) => {
      const code = err ? ((err as { code?: unknown }).code as number) : 0;
      resolve({ code: typeof code === 'number' ? code : -1, stdout, stderr });
    });
  });
}

let dir = '';
test.beforeAll(() => {
  dir = mkdtempSync(join(tmpdir(), 'sdfgraph-frames-'));
});
test.afterAll(() => rmSync(dir, { recursive: true, force: true }));

test('--frames 0:6 --fps 3 to a folder writes six PNGs, each the harness image of the scene at f / 3 s', async ({
  harness,
}) => {
  const out = join(dir, 'frames') + '/';
  const r = await sdfgraph(['render', SCENE, '--frames', '0:6', '--fps', '3', '--size', '48x32', '-o', out]);
  expect(r.stderr).toBe('');
  expect(r.code).toBe(0);
  expect(r.stdout).toMatch(
    /^wrote 6 frames 0\.\.5 at 3 fps \(2\.000 s\) to .*frames\/ \(frame-0000\.png\.\.frame-0005\.png, 48x32, 1 sample, \d+ ms\)\n$/,
  );
  expect(readdirSync(out).sort()).toEqual([0, 1, 2, 3, 4, 5].map((f) => `frame-000${f}.png`));
  const frames = [0, 3, 5].map((f) => decodePng(readFileSync(join(out, `frame-000${f}.png`))));
  // Frame 3 shows t = 1 s, halfway: keyframed x = 0 and Time 1, as a still render of that document shows it.
  const doc = JSON.parse(readFileSync(SCENE, 'utf8'));
  doc.nodes.find((n: { id: string }) => n.id === 'slide').params.offset = [0, 0, 0];
  const still = await harness.render({ doc, size: [48, 32], time: 1 });
  let worst = 0;
  for (let i = 0; i < still.data.length; i++) worst = Math.max(worst, Math.abs(still.data[i] - frames[1].data[i]));
  expect(worst, 'largest byte difference of frame 3 from the still at offset 0').toBeLessThanOrEqual(1);
  // The keyframes move the sphere left to right, the Time node up (y counts from the top).
  const [early, middle, late] = frames.map((f) => objectCentre(f));
  expect(early.x).toBeLessThan(0.38);
  expect(middle.x).toBeGreaterThan(0.45);
  expect(middle.x).toBeLessThan(0.55);
  expect(late.x).toBeGreaterThan(0.6);
  expect(early.y).toBeGreaterThan(middle.y + 0.05);
  expect(middle.y).toBeGreaterThan(late.y + 0.03);
});

test('--frames 0:12 --fps 6 to out.webm writes a 2 s VP9/VP8 video of 12 frames at i / 6 s', async () => {
  const out = join(dir, 'slide.webm');
  const r = await sdfgraph(['render', SCENE, '--frames', '0:12', '--fps', '6', '--size', '48x32', '-o', out]);
  expect(r.stderr).toBe('');
  expect(r.code).toBe(0);
  expect(r.stdout).toMatch(
    /^wrote .*slide\.webm \(12 frames 0\.\.11 at 6 fps \(2\.000 s\), vp[89], 48x32, 1 sample, \d+ ms\)\n$/,
  );
  const facts = await videoFacts(readFileSync(out));
  expect(facts.mimeType).toMatch(/^video\/webm/);
  expect([facts.width, facts.height, facts.frames]).toEqual([48, 32, 12]);
  expect(facts.duration).toBeCloseTo(2, 3);
  facts.timestamps.forEach((t, i) => expect(t).toBeCloseTo(i / 6, 3));
});

test('--frames 0:4 --fps 2 to out.mp4 writes a 2 s H.264 MP4 of 4 frames', async () => {
  const out = join(dir, 'slide.mp4');
  const r = await sdfgraph(['render', SCENE, '--frames', '0:4', '--fps', '2', '--size', '48x32', '-o', out]);
  expect(r.stderr).toBe('');
  expect(r.code).toBe(0);
  expect(r.stdout).toMatch(
    /^wrote .*slide\.mp4 \(4 frames 0\.\.3 at 2 fps \(2\.000 s\), avc, 48x32, 1 sample, \d+ ms\)\n$/,
  );
  const facts = await videoFacts(readFileSync(out));
  expect(facts.mimeType).toMatch(/^video\/mp4; codecs="avc1\./);
  expect([facts.width, facts.height, facts.frames]).toEqual([48, 32, 4]);
  expect(facts.duration).toBeCloseTo(2, 3);
  facts.timestamps.forEach((t, i) => expect(t).toBeCloseTo(i / 2, 3));
});

test('bad --frames arguments stop with a message naming the flag, exit 1 and no file', async () => {
  const cases: [string[], RegExp][] = [
    [['--frames', '6:2'], /--frames must be START:END, whole frame numbers with START < END .*\(got "6:2"\)/],
    [['--frames', '0:4', '--fps', '0'], /--fps must be a whole number of frames per second in 1\.\.240 \(got "0"\)/],
    [['--frames', '0:4', '--size', '47x32'], /--size: A video's width and height must be even \(got 47×32\)/],
    [['--fps', '12'], /--fps needs --frames START:END/],
    [['--frames', '0:4', '--webgl1'], /--webgl1 renders stills only; --frames renders with WebGL2/],
  ];
  for (const [args, message] of cases) {
    const out = join(dir, 'bad.webm');
    const r = await sdfgraph(['render', SCENE, ...args, '-o', out]);
    expect(r.code, args.join(' ')).toBe(1);
    expect(r.stderr).toMatch(message);
    expect(r.stderr).not.toMatch(/^\s+at /m);
    expect(existsSync(out)).toBe(false);
  }
  const png = await sdfgraph(['render', SCENE, '--frames', '0:4', '-o', join(dir, 'one.png')]);
  expect(png.code).toBe(1);
  expect(png.stderr).toMatch(/with --frames, -o must be OUT\.webm, OUT\.mp4 or a folder ending in \/ for PNG frames/);
  const video = await sdfgraph(['render', SCENE, '-o', join(dir, 'still.mp4')]);
  expect(video.code).toBe(1);
  expect(video.stderr).toMatch(/is a video: add --frames START:END/);
  expect(readdirSync(dir).filter((f) => /^(bad|one|still)/.test(f))).toEqual([]);
});
