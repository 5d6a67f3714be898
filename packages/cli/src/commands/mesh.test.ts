import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';

// Runs the built CLI as a user does, on the preset scene files.
const BIN = join(__dirname, '../../bin/sdfgraph.js');
const SCENES = join(__dirname, '../../../presets/scenes');
const dir = mkdtempSync(join(tmpdir(), 'sdfgraph-mesh-'));
const run = (...args: string[]) => spawnSync(process.execPath, [BIN, 'mesh', ...args], { encoding: 'utf8' });
const scene = (name: string) => join(SCENES, `${name}.sdfgraph.json`);
const out = (name: string) => join(dir, name);
/** The number after "label: " in the command's report. */
const figure = (stdout: string, label: string) => Number(new RegExp(`^${label}: (\\d+)`, 'm').exec(stdout)?.[1]);

describe('sdfgraph mesh', () => {
  it('writes a binary STL and reports triangles, vertices, time and closed', () => {
    const r = run(scene('csg-showcase'), '-o', out('csg.stl'), '--resolution', '24');
    expect(r.stderr).toBe('');
    expect(r.status).toBe(0);
    expect(r.stdout).toMatch(/^wrote .*csg\.stl \(STL, \d+ bytes\)$/m);
    expect(r.stdout).toMatch(/^closed: yes$/m);
    expect(r.stdout).toMatch(/^time: \d+\.\d\d s$/m);
    const triangles = figure(r.stdout, 'triangles');
    expect(triangles).toBeGreaterThan(500);
    // A closed mesh has V = F / 2 + chi vertices (chi = 2 - 2 genus).
    expect(Math.abs(figure(r.stdout, 'vertices') - triangles / 2)).toBeLessThan(50);
    expect(statSync(out('csg.stl')).size).toBe(84 + 50 * triangles);
    // Nothing else is left in the folder (the temporary file was renamed).
    expect(readdirSync(dir).filter((f) => f.includes('csg'))).toEqual(['csg.stl']);
  });

  it('glb, obj and ply by extension; --no-colors drops the colour properties; --method mc meshes by marching cubes', () => {
    expect(run(scene('paper-u-shape'), '-o', out('u.glb'), '--resolution', '20').status).toBe(0);
    expect(readFileSync(out('u.glb')).subarray(0, 4).toString()).toBe('glTF');
    expect(run(scene('paper-u-shape'), '-o', out('u.obj'), '--resolution', '20').status).toBe(0);
    expect(readFileSync(out('u.obj'), 'utf8')).toMatch(/^v \S+ \S+ \S+ \S+ \S+ \S+$/m);
    expect(run(scene('paper-u-shape'), '-o', out('u.ply'), '--resolution', '20', '--no-colors').status).toBe(0);
    expect(readFileSync(out('u.ply')).subarray(0, 300).toString()).not.toContain('red');
    expect(run(scene('paper-u-shape'), '-o', out('dc.stl'), '--resolution', '20').status).toBe(0);
    const mc = run(scene('paper-u-shape'), '-o', out('mc.stl'), '--resolution', '20', '--method', 'mc');
    expect(mc.status).toBe(0);
    expect(readFileSync(out('mc.stl')).equals(readFileSync(out('dc.stl')))).toBe(false);
    expect(figure(mc.stdout, 'triangles')).toBeGreaterThan(100);
  });

  it('--gpu samples in headless Chromium: the same triangle count as the CPU path here, closed', () => {
    const cpu = run(scene('csg-showcase'), '-o', out('cpu.stl'), '--resolution', '24');
    const gpu = run(scene('csg-showcase'), '-o', out('gpu.stl'), '--resolution', '24', '--gpu');
    expect(gpu.stderr).toBe('');
    expect(gpu.status).toBe(0);
    expect(gpu.stdout).toMatch(/^closed: yes$/m);
    expect(figure(gpu.stdout, 'triangles')).toBe(figure(cpu.stdout, 'triangles'));
  });

  it('--time moves the value.time nodes (the knot spins)', () => {
    expect(run(scene('paper-knot'), '-o', out('k0.stl'), '--resolution', '16').status).toBe(0);
    expect(run(scene('paper-knot'), '-o', out('k1.stl'), '--resolution', '16', '--time', '0.7').status).toBe(0);
    expect(readFileSync(out('k0.stl')).equals(readFileSync(out('k1.stl')))).toBe(false);
  });

  it('--threads 3 shares the field out to worker threads: the same file, byte for byte, as --threads 1', () => {
    const one = run(scene('paper-menger'), '-o', out('t1.ply'), '--resolution', '24', '--threads', '1');
    const three = run(scene('paper-menger'), '-o', out('t3.ply'), '--resolution', '24', '--threads', '3');
    expect([one.status, three.status]).toEqual([0, 0]);
    expect(figure(three.stdout, 'triangles')).toBeGreaterThan(1000);
    expect(readFileSync(out('t3.ply')).equals(readFileSync(out('t1.ply')))).toBe(true);
  });

  const refusals: [string, string[], RegExp][] = [
    [
      'a scene that fails validation',
      ['BROKEN', '-o', out('x.stl')],
      /is not a valid scene:\nerror: .*unknown kind "sdf\.nothing"/,
    ],
    [
      'an unbounded scene',
      [scene('paper-round-boxes'), '-o', out('x.stl')],
      /no finite bound.*--bounds X0,Y0,Z0:X1,Y1,Z1/,
    ],
    [
      'resolution 0',
      [scene('csg-showcase'), '-o', out('x.stl'), '--resolution', '0'],
      /--resolution: The resolution must be a whole number of cells from 4 to 2048 .*\(got 0\)/,
    ],
    [
      'resolution 100000',
      [scene('csg-showcase'), '-o', out('x.stl'), '--resolution', '100000'],
      /from 4 to 2048 .*\(got 100000\)/,
    ],
    [
      'a box of zero size',
      [scene('csg-showcase'), '-o', out('x.stl'), '--bounds', '0,0,0:1,0,1'],
      /--bounds: The bounds 0,0,0:1,0,1 are not a box/,
    ],
    [
      'bounds that are not two points',
      [scene('csg-showcase'), '-o', out('x.stl'), '--bounds', '1,2:3'],
      /--bounds must be X0,Y0,Z0:X1,Y1,Z1 .*\(got "1,2:3"\)/,
    ],
    [
      'an unknown extension',
      [scene('csg-showcase'), '-o', out('x.xyz')],
      /the extension must be one of \.stl, \.obj, \.ply, \.glb/,
    ],
    ['no -o', [scene('csg-showcase')], /mesh needs -o OUT\.stl/],
    ['a bad --time', [scene('csg-showcase'), '-o', out('x.stl'), '--time', 'soon'], /--time must be a finite number/],
    ['a bad --method', [scene('csg-showcase'), '-o', out('x.stl'), '--method', 'fast'], /--method must be dc .* or mc/],
    [
      '--threads 0',
      [scene('csg-showcase'), '-o', out('x.stl'), '--threads', '0'],
      /--threads must be a whole number from 1 to 64 \(got "0"\)/,
    ],
  ];
  for (const [what, args, message] of refusals) {
    it(`${what}: a clear message, exit 1, no file`, () => {
      const broken = out('broken.sdfgraph.json');
      writeFileSync(broken, readFileSync(scene('csg-showcase'), 'utf8').replace('"sdf.box"', '"sdf.nothing"'));
      const r = run(...args.map((a) => (a === 'BROKEN' ? broken : a)));
      expect(r.status).toBe(1);
      expect(r.stderr).toMatch(message);
      expect(r.stderr).not.toMatch(/\n\s+at /);
      expect(existsSync(out('x.stl')) || existsSync(out('x.xyz'))).toBe(false);
    });
  }

  it('a failure leaves an existing output file as it was', () => {
    writeFileSync(out('keep.stl'), 'keep me');
    const r = run(scene('paper-round-boxes'), '-o', out('keep.stl'));
    expect(r.status).toBe(1);
    expect(readFileSync(out('keep.stl'), 'utf8')).toBe('keep me');
    expect(readdirSync(dir).filter((f) => f.includes('keep'))).toEqual(['keep.stl']);
  });
});
