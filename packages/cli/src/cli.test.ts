import { execFileSync, spawnSync } from 'node:child_process';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { compileGraph, createEvaluator, sampleDocument } from '@sdfgraph/compiler';
import { serializeDocument } from '@sdfgraph/graph';

// Runs the built CLI exactly as a user does (`npx sdfgraph` resolves to this bin).
const BIN = join(__dirname, '../bin/sdfgraph.js');
const dir = mkdtempSync(join(tmpdir(), 'sdfgraph-cli-'));
const file = (name: string, text: string) => {
  const p = join(dir, name);
  writeFileSync(p, text);
  return p;
};
const run = (...args: string[]) => spawnSync(process.execPath, [BIN, ...args], { encoding: 'utf8' });
const good = file('good.sdfgraph.json', serializeDocument(sampleDocument('op.smoothUnion')));

describe('sdfgraph CLI', () => {
  it('validate: exit 0 for a valid file', () => {
    const r = run('validate', good);
    expect(r.status).toBe(0);
    expect(r.stdout).toMatch(/valid \(\d+ nodes, \d+ edges\)/);
  });

  it('validate: exit 1 and every problem on its own line, no stack trace', () => {
    const doc = JSON.parse(serializeDocument(sampleDocument('op.smoothUnion')));
    doc.nodes[0].params.radius = -4;
    doc.nodes[1].kind = 'sdf.nothing';
    doc.edges.push({ from: { node: 'ghost', port: 'out' }, to: { node: 'out', port: 'shape' } });
    const r = run('validate', file('bad.json', JSON.stringify(doc)));
    expect(r.status).toBe(1);
    const lines = r.stdout.trim().split('\n');
    expect(lines).toHaveLength(3);
    expect(r.stdout).toContain('unknown kind "sdf.nothing"');
    expect(r.stdout).toContain('starts at node "ghost", which does not exist');
    expect(lines.every((l) => l.startsWith('error: '))).toBe(true);
    expect(r.stdout).toContain('must be between 0.001 and 100 (got -4)');
    expect(r.stdout + r.stderr).not.toMatch(/\n\s+at /);
  });

  it('reports a missing file and broken JSON clearly', () => {
    const missing = run('validate', join(dir, 'nope.json'));
    expect(missing.status).toBe(1);
    expect(missing.stderr).toBe(`sdfgraph: cannot read ${join(dir, 'nope.json')}: no such file\n`);
    const broken = run('compile', file('broken.json', '{"format": "sdfgraph",'));
    expect(broken.status).toBe(1);
    expect(broken.stderr).toMatch(/is not a valid scene:\nerror: \(file\): The file is not valid JSON/);
  });

  it('compile: every target equals the compiler output; -o writes the file', () => {
    const doc = sampleDocument('op.smoothUnion');
    for (const target of ['webgl2', 'webgl1', 'snippet'] as const) {
      const r = run('compile', good, '--target', target);
      expect(r.status).toBe(0);
      expect(r.stdout).toBe(compileGraph(doc, { target }).code);
    }
    const baked = run('compile', good, '--target', 'snippet', '--bake');
    expect(baked.stdout).toBe(compileGraph(doc, { target: 'snippet', bake: true }).code);
    expect(baked.stdout).not.toContain('sg_P[');
    const out = join(dir, 'out.glsl');
    expect(run('compile', good, '-o', out).status).toBe(0);
    expect(execFileSync('cat', [out], { encoding: 'utf8' })).toContain('void main()');
    const bad = run('compile', good, '--target', 'hlsl');
    expect(bad.status).toBe(1);
    expect(bad.stderr).toContain('unknown target "hlsl"');
  });

  it("compile: full shaders are the variant of the scene's render options", () => {
    const doc = { ...sampleDocument('op.smoothUnion'), render: { classic: true, mode: 'depth' as const } };
    const r = run('compile', file('classic.sdfgraph.json', serializeDocument(doc)), '--target', 'webgl2');
    expect(r.status).toBe(0);
    expect(r.stdout).toBe(
      compileGraph(doc, {
        target: 'webgl2',
        features: { classic: true, mode: 'depth', shadows: false, ao: false, fog: false },
      }).code,
    );
    expect(r.stdout).toContain('// sdfgraph ray-march shader (webgl2): mode depth, classic march,');
  });

  it('eval: one distance per point, equal to the CPU evaluator', () => {
    const r = run('eval', good, '0,0,0', '3,0,0', '-1.5,2,0.25');
    expect(r.status).toBe(0);
    const ev = createEvaluator(sampleDocument('op.smoothUnion'));
    if (!ev.ok) throw new Error('evaluator');
    const expected = [
      [0, 0, 0],
      [3, 0, 0],
      [-1.5, 2, 0.25],
    ].map((p) => ev.value.distance(p as [number, number, number]));
    expect(r.stdout.trim().split('\n').map(Number)).toEqual(expected);
    const bad = run('eval', good, '1,2');
    expect(bad.status).toBe(1);
    expect(bad.stderr).toContain('"1,2" is not a point');
  });

  it('kinds: lists the catalog, as text and JSON', () => {
    const text = run('kinds');
    expect(text.status).toBe(0);
    expect(text.stdout).toContain('sdf.sphere');
    const json = JSON.parse(run('kinds', '--json').stdout);
    expect(json.find((k: { id: string }) => k.id === 'fractal.mandelbulb')).toBeTruthy();
  });
});
