import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import type { SceneDocument } from '@sdfgraph/graph';

// Runs the built CLI as a user does, on a scene whose sphere grows from radius 1 to 2 over 2 s, then loops.
const BIN = join(__dirname, '../bin/sdfgraph.js');
const dir = mkdtempSync(join(tmpdir(), 'sdfgraph-keys-'));
const run = (...args: string[]) => spawnSync(process.execPath, [BIN, ...args], { encoding: 'utf8' });

const growing: SceneDocument = {
  format: 'sdfgraph',
  version: 2,
  nodes: [
    { id: 'ball', kind: 'sdf.sphere', params: { radius: 0.5 }, position: { x: 0, y: 0 } },
    { id: 'out', kind: 'scene.output', params: {}, position: { x: 200, y: 0 } },
  ],
  edges: [{ from: { node: 'ball', port: 'out' }, to: { node: 'out', port: 'shape' } }],
  output: 'out',
  animation: {
    duration: 2,
    tracks: [
      {
        target: { node: 'ball', param: 'radius' },
        keys: [
          { t: 0, value: 1 },
          { t: 2, value: 2 },
        ],
      },
    ],
  },
};
const file = join(dir, 'growing.sdfgraph.json');
writeFileSync(file, JSON.stringify(growing));

describe('--time honours keyframes', () => {
  it('eval: the distance at the centre is minus the animated radius (linear, then looped)', () => {
    const at = (t: string) => {
      const r = run('eval', file, '0,0,0', '--time', t);
      expect(r.stderr).toBe('');
      return Number(r.stdout.trim());
    };
    expect(at('0')).toBeCloseTo(-1, 9);
    expect(at('0.5')).toBeCloseTo(-1.25, 9);
    expect(at('2')).toBeCloseTo(-2, 9);
    // Past the end, the loop [0, 2] repeats: 3 s shows 1 s.
    expect(at('3')).toBeCloseTo(-1.5, 9);
  });

  it('mesh: the sphere meshed at 2 s reaches twice as far as at 0 s', () => {
    const reach = (t: string) => {
      const obj = join(dir, `ball-${t}.obj`);
      const r = run('mesh', file, '-o', obj, '--resolution', '16', '--time', t);
      expect(r.stderr).toBe('');
      expect(r.status).toBe(0);
      let far = 0;
      for (const m of readFileSync(obj, 'utf8').matchAll(/^v (\S+) (\S+) (\S+)/gm))
        far = Math.max(far, Math.hypot(Number(m[1]), Number(m[2]), Number(m[3])));
      return far;
    };
    expect(reach('0')).toBeCloseTo(1, 1);
    expect(reach('2')).toBeCloseTo(2, 1);
  });
});
