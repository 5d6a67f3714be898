import { describe, expect, it } from 'vitest';
import { estimateTriangles, sceneBounds } from './bounds.js';
import { meshDocument } from './meshDocument.js';
import { preset, single } from './testing/scenes.js';

describe('sceneBounds', () => {
  it('tightens the bounding sphere to the shape: a box of half size 0.8, 0.5, 0.3 within a scan cell', () => {
    const b = sceneBounds(single('sdf.box', { size: [0.8, 0.5, 0.3] }));
    // The sphere's cube is 1.99 across; a scan cell is 1/24 of it, and the box keeps one more each side.
    const cell = (2 * Math.hypot(0.8, 0.5, 0.3)) / 24;
    [0.8, 0.5, 0.3].forEach((h, a) => {
      expect(b.max[a]).toBeGreaterThan(h);
      expect(b.max[a]).toBeLessThan(h + 3 * cell);
      expect(b.min[a]).toBeCloseTo(-b.max[a], 6);
    });
  });

  it('leaves out the ground plane: the Menger sponge preset (its cube spans y 0..2) is bounded near its cube', () => {
    const b = sceneBounds(preset('paper-menger'));
    // Its bounding sphere's cube reaches y = 1 - sqrt(3) = -0.73; a scan cell is 0.144.
    expect(b.min[1]).toBeGreaterThan(-0.45);
    expect(b.min[1]).toBeLessThan(0);
    expect(b.max[1]).toBeGreaterThan(2);
    expect(b.max[1]).toBeLessThan(2.45);
  });

  it('an unbounded scene: MeshError unbounded, saying to give --bounds', () => {
    expect(() => sceneBounds(preset('paper-round-boxes'))).toThrow(/--bounds X0,Y0,Z0:X1,Y1,Z1/);
  });
});

describe('estimateTriangles', () => {
  for (const [name, doc] of [
    ['a sphere', single('sdf.sphere', { radius: 1 })],
    ['csg-showcase', preset('csg-showcase')],
  ] as const) {
    it(`${name}: within 30 % of the triangles meshing gives at 64`, async () => {
      const estimate = estimateTriangles(doc, 64);
      const { stats } = await meshDocument(doc, { resolution: 64, colors: false });
      expect(Math.abs(estimate / stats.triangles - 1)).toBeLessThan(0.3);
    });
  }
});
