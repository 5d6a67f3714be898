import { describe, expect, it } from 'vitest';
import { CATALOG } from '@sdfgraph/compiler';
import { defaultScene } from '../defaultScene';
import { connectionProblem } from './connection';
import { formatParam } from './format';
import { hexToLinear, linearToHex } from './color';

describe('connection checks', () => {
  const doc = defaultScene(CATALOG);
  it('lets a wire replace the one on a taken single input', () => {
    expect(
      connectionProblem(doc, CATALOG, { node: 'box1', port: 'out' }, { node: 'smoothUnion1', port: 'a' }),
    ).toBeNull();
  });
  it('explains type mismatches and cycles', () => {
    expect(
      connectionProblem(doc, CATALOG, { node: 'sphere1', port: 'out' }, { node: 'smoothUnion1', port: 'k' }),
    ).toMatch(/outputs sdf.*takes float/);
    expect(
      connectionProblem(doc, CATALOG, { node: 'union1', port: 'out' }, { node: 'translate1', port: 'shape' }),
    ).toMatch(/cycle/);
  });
});

describe('display helpers', () => {
  it('formats params compactly', () => {
    const float = { name: 'r', type: 'float', default: 0, min: 0, max: 1 } as const;
    expect(formatParam(float, 0.8)).toBe('0.80');
    expect(formatParam({ name: 'v', type: 'vec3', default: [0, 0, 0] }, [0.5, 1, 0.25])).toBe('0.50 1 0.25');
    expect(formatParam({ name: 'b', type: 'bool', default: false }, true)).toBe('on');
  });
  it('converts colours between linear values and sRGB hex', () => {
    expect(linearToHex([1, 0, 0])).toBe('#ff0000');
    expect(hexToLinear('#ffffff')).toEqual([1, 1, 1]);
    const back = hexToLinear(linearToHex([0.2, 0.5, 0.8]))!;
    back.forEach((c, i) => expect(c).toBeCloseTo([0.2, 0.5, 0.8][i], 2));
    expect(hexToLinear('red')).toBeNull();
  });
});
