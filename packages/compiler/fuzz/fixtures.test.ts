import { describe, expect, it } from 'vitest';
import { decodeValue, encodeValue } from './fixtures.js';

describe('fuzz fixtures', () => {
  it('keep what JSON cannot: NaN, -0, undefined, holes, shared and cyclic references, own __proto__ keys', () => {
    const shared = { x: NaN };
    const value: Record<string, unknown> = {
      a: shared,
      b: shared,
      // eslint-disable-next-line no-sparse-arrays -- the hole is one of the values under test
      c: [1, , -0],
      d: undefined,
      e: Infinity,
      n: 10n,
      proto: JSON.parse('{"__proto__": {"p": 1}}'),
    };
    value.self = value;
    const back = decodeValue(JSON.parse(JSON.stringify(encodeValue(value)))) as typeof value;
    expect(back.a).toBe(back.b);
    expect(back.self).toBe(back);
    expect((back.a as { x: number }).x).toBeNaN();
    expect(Object.is((back.c as number[])[2], -0)).toBe(true);
    expect(1 in (back.c as number[])).toBe(false);
    expect('d' in back && back.d === undefined).toBe(true);
    expect(back.e).toBe(Infinity);
    expect(back.n).toBe(10n);
    expect(Object.keys(back.proto as object)).toEqual(['__proto__']);
  });

  it('keep null prototypes, frozen objects and throwing getters, and nest 10^5 deep without recursion', () => {
    const bare = Object.freeze(Object.assign(Object.create(null), { k: 1 }));
    const getter = Object.defineProperty({}, 'kind', {
      enumerable: true,
      get: () => {
        throw new Error('x');
      },
    });
    let deep: unknown = 1;
    for (let i = 0; i < 100_000; i++) deep = [deep];
    const back = decodeValue(encodeValue({ bare, getter, deep })) as {
      bare: object;
      getter: { kind: string };
      deep: unknown;
    };
    expect(Object.getPrototypeOf(back.bare)).toBeNull();
    expect(Object.isFrozen(back.bare)).toBe(true);
    expect(() => back.getter.kind).toThrow();
    let depth = 0;
    for (let v = back.deep; Array.isArray(v); v = v[0]) depth++;
    expect(depth).toBe(100_000);
  });
});
