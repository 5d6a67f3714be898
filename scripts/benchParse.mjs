// `node scripts/benchParse.mjs [--runs N]`: times the CPU-side limits of docs/reliability.md ("Evaluation and
// parsing limits"): parseDocument on 4 MB files of one array, the same file opened from a share link, and
// the CPU evaluator on a chain of smooth unions that share both inputs. Bundles the TypeScript sources with
// esbuild (no build needed) and prints the median wall time of N runs (5 by default), the process's CPU time
// (steadier on a busy machine; it includes the collector's threads) and the heap each run leaves allocated
// (garbage included; run with --expose-gc for a clean baseline). JSON.parse alone is the floor.
import { build } from 'esbuild';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const runsAt = process.argv.indexOf('--runs');
const runs = runsAt > 0 ? Number(process.argv[runsAt + 1]) : 5;
const out = mkdtempSync(join(tmpdir(), 'sdfgraph-bench-parse-'));
const entry = `export { parseDocument, LIMITS } from '@sdfgraph/graph';
export { CATALOG, createEvaluator } from '@sdfgraph/compiler';
export { decodeShareHash, SHARE_PREFIX, toBase64Url } from './apps/editor/src/store/share.ts';
export { deflateSync } from 'fflate';
`;

try {
  await build({
    stdin: { contents: entry, resolveDir: root, loader: 'ts' },
    bundle: true,
    platform: 'node',
    format: 'esm',
    target: 'node20',
    conditions: ['source'],
    logLevel: 'warning',
    outfile: join(out, 'bench.mjs'),
  });
  const m = await import(pathToFileURL(join(out, 'bench.mjs')).href);
  const shell = {
    format: 'sdfgraph',
    version: 1,
    nodes: [{ id: 'out', kind: 'scene.output', params: {}, position: { x: 0, y: 0 } }],
    edges: [],
    output: 'out',
  };
  /** A file just under the size limit: the shell with one extra field holding an array of `item`. */
  const oneArray = (item) => {
    const base = JSON.stringify(shell);
    const count = Math.floor((m.LIMITS.fileBytes - base.length - 20) / (item.length + 1));
    return base.replace('"output"', `"extra":[${`${item},`.repeat(count - 1)}${item}],"output"`);
  };
  const numbers = oneArray('0');
  const objects = oneArray('{}');
  const link = m.SHARE_PREFIX + m.toBase64Url(m.deflateSync(new TextEncoder().encode(numbers), { level: 9 }));
  const chain = (() => {
    const doc = {
      ...shell,
      nodes: [{ id: 's', kind: 'sdf.sphere', params: { radius: 1 }, position: { x: 0, y: 0 } }, ...shell.nodes],
      edges: [],
    };
    let prev = 's';
    for (let i = 0; i < 200; i++) {
      doc.nodes.push({ id: `u${i}`, kind: 'op.smoothUnion', params: { k: 0.01 }, position: { x: 0, y: 0 } });
      doc.edges.push(
        { from: { node: prev, port: 'out' }, to: { node: `u${i}`, port: 'a' } },
        { from: { node: prev, port: 'out' }, to: { node: `u${i}`, port: 'b' } },
      );
      prev = `u${i}`;
    }
    doc.edges.push({ from: { node: prev, port: 'out' }, to: { node: 'out', port: 'shape' } });
    const ev = m.createEvaluator(doc);
    if (!ev.ok) throw new Error(ev.diagnostics[0].message);
    return ev.value;
  })();

  const cases = [
    ['JSON.parse alone, 2.1 M numbers (the floor)', () => JSON.parse(numbers)],
    ['parseDocument, 4 MB: one array of 2.1 M numbers', () => m.parseDocument(numbers, m.CATALOG)],
    ['JSON.parse alone, 1.4 M empty objects (the floor)', () => JSON.parse(objects)],
    ['parseDocument, 4 MB: one array of 1.4 M empty objects', () => m.parseDocument(objects, m.CATALOG)],
    [
      `decodeShareHash, a ${(link.length / 1024).toFixed(1)} kB link inflating to the 4 MB numbers file`,
      () => m.decodeShareHash(link, m.CATALOG),
    ],
    ['CPU evaluator, 200 smooth unions sharing both inputs, one point', () => chain.distance([0.3, 1.7, -0.4])],
  ];
  for (const [name, run] of cases) {
    const times = [];
    const cpu = [];
    const heaps = [];
    for (let i = 0; i < runs; i++) {
      globalThis.gc?.();
      const heap = process.memoryUsage().heapUsed;
      const start = performance.now();
      const cpuStart = process.cpuUsage();
      run();
      const used = process.cpuUsage(cpuStart);
      times.push(performance.now() - start);
      cpu.push((used.user + used.system) / 1000);
      heaps.push(process.memoryUsage().heapUsed - heap);
    }
    const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
    console.log(
      `${name}: ${median(times).toFixed(1)} ms (CPU ${median(cpu).toFixed(1)} ms), heap +${(median(heaps) / 1024 / 1024).toFixed(0)} MB (median of ${runs})`,
    );
  }
} finally {
  rmSync(out, { recursive: true, force: true });
}
