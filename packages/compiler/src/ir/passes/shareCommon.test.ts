import { describe, expect, it } from 'vitest';
import { compileGraph } from '../../compile.js';
import { diamond } from '../../../fuzz/hostile.js';

describe('shareCommon', () => {
  it('keys a value reused on every level by structure, not by its spelled-out expression', () => {
    // Each level adds the previous value to itself: spelled out, the key doubled per level
    // (26 levels ran 40 s and then threw "Invalid string length").
    const start = performance.now();
    const r = compileGraph(diamond(40, false, true), { target: 'snippet' });
    expect(performance.now() - start).toBeLessThan(2000);
    expect(r.ok).toBe(true);
    expect((r.sceneCode.match(/= \(sg_/g) ?? []).length).toBeLessThanOrEqual(2 * 2 * 40);
  });
});
