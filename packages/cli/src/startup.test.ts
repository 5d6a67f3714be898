import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { describe, expect, it } from 'vitest';
import { sampleDocument } from '@sdfgraph/compiler';
import { serializeDocument } from '@sdfgraph/graph';

// The light commands must not load three.js, the renderer's main entry or the browser side:
// those cost about a second of start-up (issue 13, item 8). A module-resolution hook, registered
// before the CLI starts, writes down every module the CLI loads.
const BIN = join(__dirname, '../bin/sdfgraph.js');
const dir = mkdtempSync(join(tmpdir(), 'sdfgraph-startup-'));
const hooks = join(dir, 'hooks.mjs');
writeFileSync(
  hooks,
  `import { appendFileSync } from 'node:fs';
export async function resolve(specifier, context, next) {
  const r = await next(specifier, context);
  appendFileSync(process.env.SDFGRAPH_LOAD_LOG, r.url + '\\n');
  return r;
}
`,
);
const register = join(dir, 'register.mjs');
writeFileSync(
  register,
  `import { register } from 'node:module';\nregister(${JSON.stringify(pathToFileURL(hooks).href)});\n`,
);
const scene = join(dir, 'scene.sdfgraph.json');
writeFileSync(scene, serializeDocument(sampleDocument('op.smoothUnion')));

/** Runs the CLI and returns its exit code and every module URL it loaded. */
function loaded(name: string, args: string[]): { status: number | null; urls: string[] } {
  const log = join(dir, `${name}.log`);
  writeFileSync(log, '');
  const r = spawnSync(process.execPath, ['--import', pathToFileURL(register).href, BIN, ...args], {
    encoding: 'utf8',
    env: { ...process.env, SDFGRAPH_LOAD_LOG: log },
  });
  return { status: r.status, urls: readFileSync(log, 'utf8').split('\n').filter(Boolean) };
}

const HEAVY = new RegExp(
  [
    /\/node_modules\/(three|playwright-core|pngjs)\//,
    /\/packages\/renderer\/(src|dist)\/(index|RaymarchRenderer|controls|viewController)\./,
    /\/packages\/presets\//,
    /\/packages\/cli\/(src|dist)\/(headless|bench\/|commands\/benchRun)/,
  ]
    .map((part) => part.source)
    .join('|'),
);

describe('CLI start-up', () => {
  const commands: [string, string[]][] = [
    ['validate', ['validate', scene]],
    ['compile', ['compile', scene, '--target', 'shadertoy', '-o', join(dir, 'out.glsl')]],
    ['eval', ['eval', scene, '0,0,0']],
    ['kinds', ['kinds']],
    ['mesh --help', ['mesh', '--help']],
  ];
  for (const [name, args] of commands) {
    it(`${name} loads no three.js, renderer entry, presets or browser code`, () => {
      const { status, urls } = loaded(name, args);
      expect(status).toBe(0);
      // The hook saw the CLI load the compiler, so an empty list cannot pass for a clean one.
      expect(urls.some((u) => /\/packages\/compiler\/(src|dist)\/index\./.test(u))).toBe(true);
      expect(urls.filter((u) => HEAVY.test(u))).toEqual([]);
    });
  }

  it("mesh refuses bad flags before loading three.js, and loads only three's core and exporters to write", () => {
    const refused = loaded('mesh-refused', ['mesh', scene, '-o', join(dir, 'x.stl'), '--resolution', '0']);
    expect(refused.status).toBe(1);
    expect(refused.urls.filter((u) => HEAVY.test(u))).toEqual([]);
    const wrote = loaded('mesh', ['mesh', scene, '-o', join(dir, 'x.glb'), '--resolution', '8']);
    expect(wrote.status).toBe(0);
    const three = wrote.urls.filter((u) => /\/node_modules\/three\//.test(u));
    expect(three.some((u) => /exporters\/GLTFExporter\.js$/.test(u))).toBe(true);
    // three's build (its renderer code is part of three.module.js, never run) and the exporters only.
    expect(
      three.filter((u) => !/\/three\/(build\/three\.(module|core)\.js|examples\/jsm\/(exporters|utils)\/)/.test(u)),
    ).toEqual([]);
    expect(wrote.urls.filter((u) => HEAVY.test(u) && !/\/node_modules\/three\//.test(u))).toEqual([]);
  });

  it('the same check sees bench load them (it can fail), and render refuse bad flags before loading them', () => {
    // --export-gpu only writes shader files, but bench loads its modules and the browser side to run.
    const bench = loaded('bench', ['bench', '--export-gpu', join(dir, 'gpu')]);
    expect(bench.status).toBe(0);
    expect(bench.urls.some((u) => /\/node_modules\/playwright-core\//.test(u))).toBe(true);
    const render = loaded('render', ['render', scene, '-o', join(dir, 'x.png'), '--size', 'big']);
    expect(render.status).toBe(1);
    expect(render.urls.filter((u) => HEAVY.test(u))).toEqual([]);
  });
});
