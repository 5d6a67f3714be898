import { describe, expect, it } from 'vitest';
import { compileGraph } from '../compile.js';
import { diamond } from '../../fuzz/hostile.js';
import { MAX_SCENE_LINES } from './glsl.js';

describe('emitGlsl size budget', () => {
  it('refuses a scene whose shared shape is needed at exponentially many points, naming the node', () => {
    // 20 levels, each using the last one directly and moved: the sphere is needed at 2^20 points
    // (this ran 56 s and produced a 375 MB shader).
    const r = compileGraph(diamond(20, true), { target: 'webgl2' });
    expect(r.ok).toBe(false);
    expect(r.diagnostics).toHaveLength(1);
    expect(r.diagnostics[0]).toMatchObject({ severity: 'error', code: 'too-large', path: 'nodes[0]', nodeId: 's' });
    expect(r.diagnostics[0].message).toContain(`would pass ${MAX_SCENE_LINES} lines`);
  });

  it('still compiles a shape shared at one point on every level', () => {
    const r = compileGraph(diamond(200, false), { target: 'snippet' });
    expect(r.ok).toBe(true);
    expect(r.sceneCode.split('\n').length).toBeLessThan(2000);
  });
});
