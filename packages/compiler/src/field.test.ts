import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { createEvaluator } from './evaluator.js';
import { createSceneField } from './field.js';

const SCENES = join(__dirname, '../../presets/scenes');
const scene = (name: string) => JSON.parse(readFileSync(join(SCENES, `${name}.sdfgraph.json`), 'utf8'));

describe('createSceneField', () => {
  for (const name of ['csg-showcase', 'paper-menger', 'paper-knot']) {
    it(`${name}: the same distance and material as the evaluator at 200 points`, () => {
      const doc = scene(name);
      const ev = createEvaluator(doc, 0.7);
      const f = createSceneField(doc, 0.7);
      if (!ev.ok || !f.ok) throw new Error('invalid preset');
      for (let i = 0; i < 200; i++) {
        const p: [number, number, number] = [
          Math.sin(i * 1.7) * 2.5,
          1 + Math.cos(i * 0.9) * 1.5,
          Math.sin(i * 0.31) * 2.5,
        ];
        const s = ev.value.sample(p);
        expect(f.value.distance(...p)).toBe(s.d);
        expect(f.value.material(...p)).toEqual(s.material);
      }
    });
  }

  // The estimate may undercut the distance to its bounding sphere, so where culling skips it the
  // evaluator returns the plane's larger distance: the plain minimum is never larger, same sign.
  it('mandelbulb: never larger than the culled evaluator, of the same sign, equal inside the bound', () => {
    const doc = scene('mandelbulb');
    const ev = createEvaluator(doc);
    const f = createSceneField(doc);
    if (!ev.ok || !f.ok) throw new Error('invalid preset');
    let near = 0;
    for (let i = 0; i < 400; i++) {
      const p: [number, number, number] = [
        Math.sin(i * 1.7) * 1.2,
        1.25 + Math.cos(i * 0.9) * 1.2,
        Math.sin(i * 0.31) * 1.2,
      ];
      const d = ev.value.distance(p);
      const fast = f.value.distance(...p);
      expect(fast).toBeLessThanOrEqual(d);
      expect(Math.sign(fast)).toBe(Math.sign(d));
      if (Math.hypot(p[0], p[1] - 1.25, p[2]) < 1) {
        near++;
        expect(fast).toBe(d);
      }
    }
    expect(near).toBeGreaterThan(20);
  });

  it('leaves out the ground plane on request, and bounds what is left', () => {
    const doc = scene('paper-menger');
    const all = createSceneField(doc);
    const objects = createSceneField(doc, 0, { objectsOnly: true });
    if (!all.ok || !objects.ok) throw new Error('invalid preset');
    expect(all.value.bound).toBeNull();
    expect(objects.value.groundRemoved).toBe(true);
    expect(objects.value.bound!.radius).toBeCloseTo(Math.sqrt(3), 6);
    // Far below the sponge the plane is near; without it the sponge is the nearest surface.
    expect(all.value.distance(0, -1, 0)).toBeLessThan(1.5);
    expect(objects.value.distance(0, -1, 0)).toBeCloseTo(1, 6);
  });
});
