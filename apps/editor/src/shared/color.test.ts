import { describe, expect, it } from 'vitest';
import { hexToLinear, linearToHex, parseHexColor } from './color';

describe('typed hex colours', () => {
  it('accepts #rrggbb and #rgb, with or without #, in any case', () => {
    expect(parseHexColor('#E7957C')).toBe('#e7957c');
    expect(parseHexColor(' e7957c ')).toBe('#e7957c');
    expect(parseHexColor('#f80')).toBe('#ff8800');
    expect(parseHexColor('F80')).toBe('#ff8800');
  });

  it('refuses anything else', () => {
    for (const bad of ['', '#', '#12', '#1234', '#12345g', 'red', '#1234567', 'rgb(1,2,3)'])
      expect(parseHexColor(bad), bad).toBeNull();
  });

  it('round-trips through the linear values the document stores', () => {
    const v = hexToLinear(parseHexColor('#e7957c')!)!;
    expect(v).toEqual([0.7991, 0.3005, 0.2016]);
    expect(linearToHex(v)).toBe('#e7957c');
  });
});
