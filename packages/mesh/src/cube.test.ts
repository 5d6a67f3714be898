import { describe, expect, it } from 'vitest';
import { cellTopology, EDGE_CORNERS } from './cube.js';
import { symmetricEigen } from './qef.js';

describe('cellTopology', () => {
  it('puts every crossed edge of every sign pattern and face decision in exactly one loop, each loop closed', () => {
    let loops = 0;
    const wrong: string[] = [];
    for (let inside = 1; inside < 255; inside++)
      for (let joins = 0; joins < 64; joins++) {
        const t = cellTopology(inside, joins);
        const crossed = EDGE_CORNERS.map(([a, b]) => ((inside >> a) & 1) !== ((inside >> b) & 1));
        const seen = t.loops
          .flat()
          .sort((a, b) => a - b)
          .join();
        const short = t.loops.some((loop) => loop.length < 3);
        const loopOf = crossed.some((c, e) => t.loopOf[e] >= 0 !== c);
        if (seen !== crossed.flatMap((c, e) => (c ? [e] : [])).join() || short || loopOf)
          wrong.push(`${inside}/${joins}`);
        loops += t.loops.length;
      }
    expect(wrong).toEqual([]);
    expect(loops).toBeGreaterThan(254 * 64);
    // One corner inside: one loop of its three edges, (t,0,0) -> (0,t,0) -> (0,0,t): right-handed
    // about (1,1,1), away from the inside corner.
    expect(cellTopology(1, 0).loops).toEqual([[0, 4, 8]]);
  });

  it('joins or separates the inside corners of an ambiguous face as the decider says', () => {
    // Corners 0 and 3 (a diagonal of face z = 0) inside: two loops when separated, one when joined.
    expect(cellTopology(0b1001, 0).loops.length).toBe(2);
    expect(cellTopology(0b1001, 1 << 4).loops.length).toBe(1);
  });
});

describe('symmetricEigen', () => {
  it('diagonalises a symmetric matrix: A v = lambda v for each pair', () => {
    const a = [4, 1, -2, 3, 0.5, 2];
    const m = [
      [a[0], a[1], a[2]],
      [a[1], a[3], a[4]],
      [a[2], a[4], a[5]],
    ];
    const { values, vectors } = symmetricEigen(a);
    for (let i = 0; i < 3; i++) {
      const v = [vectors[0][i], vectors[1][i], vectors[2][i]];
      for (let r = 0; r < 3; r++)
        expect(m[r][0] * v[0] + m[r][1] * v[1] + m[r][2] * v[2]).toBeCloseTo(values[i] * v[r], 10);
    }
    expect(values.reduce((s, x) => s + x, 0)).toBeCloseTo(9, 10);
  });
});
