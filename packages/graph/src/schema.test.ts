import { isDeepStrictEqual } from 'node:util';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { LIMITS } from './limits.js';
import { edgeSchema, nodeSchema, plainEdge, plainNode } from './schema.js';

/** Values near every rule of the schemas: lengths at and past the limits, non-finite and huge numbers, wrong types. */
const tricky = fc.oneof(
  fc.constantFrom(
    0,
    -0,
    1.5,
    -LIMITS.maxAbsNumber,
    LIMITS.maxAbsNumber,
    LIMITS.maxAbsNumber + 1,
    NaN,
    Infinity,
    -Infinity,
  ),
  fc.constantFrom(
    true,
    false,
    null,
    undefined,
    '',
    'a',
    'A',
    '1',
    'x-y',
    'x y',
    '__proto__',
    'constructor',
    '#ff8800',
    '#FF88',
    'radius',
  ),
  fc.constantFrom(
    'a'.repeat(LIMITS.idLength),
    'a'.repeat(LIMITS.idLength + 1),
    'k'.repeat(LIMITS.kindLength + 1),
    'l'.repeat(LIMITS.labelLength + 1),
  ),
  fc.string({ maxLength: 6 }),
  fc.double(),
  fc.array(fc.oneof(fc.double(), fc.constant(NaN), fc.string({ maxLength: 2 })), { maxLength: 4 }),
);
const key = fc.oneof(
  fc.constantFrom('radius', 'size', 'k', 'aB1', '__proto__', 'A', '1a', '', 'a'.repeat(LIMITS.idLength + 1)),
  fc.string({ maxLength: 4 }),
);
// JSON.parse makes "__proto__" an own key; so does this.
const record = <T>(entries: [string, T][]) =>
  JSON.parse(JSON.stringify(Object.fromEntries(entries.filter(([, v]) => v !== undefined)))) as Record<string, unknown>;
const params = fc.array(fc.tuple(key, tricky), { maxLength: 5 }).map((e) => {
  const out: Record<string, unknown> = {};
  for (const [k, v] of e)
    Object.defineProperty(out, k, { value: v, enumerable: true, writable: true, configurable: true });
  return out;
});
const position = fc.oneof(
  fc.record({ x: tricky, y: tricky }),
  fc.record({ x: fc.double(), y: fc.double() }),
  fc.record({ x: fc.integer(), y: fc.integer(), z: fc.integer() }),
  tricky,
);
const node = fc.record(
  {
    id: fc.oneof(fc.constantFrom('s1', 'out', 'a_b-C'), tricky),
    kind: fc.oneof(fc.constantFrom('sdf.sphere', 'op.union'), tricky),
    params: fc.oneof(params, tricky),
    position,
    label: fc.oneof(fc.string({ maxLength: 8 }), tricky),
    color: fc.oneof(fc.constantFrom('#00ff00', '#00FF0'), tricky),
    extra: tricky,
  },
  { requiredKeys: [] },
);
const small = fc.integer({ min: -1e6, max: 1e6 });
// A valid node with a few fields replaced (or added) from the tricky values: most cases sit right at a rule.
const validNode = fc.record(
  {
    id: fc.constantFrom('s1', 'out', 'a_b-C', 'a'.repeat(LIMITS.idLength)),
    kind: fc.constantFrom('sdf.sphere', 'op.union', 'k'.repeat(LIMITS.kindLength)),
    params: fc.dictionary(
      fc.constantFrom('radius', 'size', 'k', 'aB1'),
      fc.oneof(
        fc.double({ min: -1e6, max: 1e6, noNaN: true }),
        fc.boolean(),
        fc.constantFrom('xz', ''),
        fc.tuple(small, small, small),
      ),
    ),
    position: fc.record({ x: small, y: fc.double({ min: -1e6, max: 1e6, noNaN: true }) }),
    label: fc.string({ maxLength: 8 }),
    color: fc.constantFrom('#00ff00', '#ABCDEF'),
  },
  { requiredKeys: ['id', 'kind', 'params', 'position'] },
);
const fields = fc.constantFrom('id', 'kind', 'params', 'position', 'label', 'color', 'extra');
const mutated = fc
  .tuple(validNode, fc.array(fc.tuple(fields, fc.oneof(tricky, params, position)), { maxLength: 2 }))
  .map(([n, changes]) => {
    const out: Record<string, unknown> = { ...n };
    for (const [k, v] of changes) out[k] = v;
    return out;
  });
const port = fc.oneof(
  fc.record(
    { node: fc.oneof(fc.constant('s1'), tricky), port: fc.oneof(fc.constantFrom('out', 'shape', 'Out'), tricky) },
    { requiredKeys: [] },
  ),
  tricky,
);
const edge = fc.oneof(
  fc.record({ from: port, to: port }),
  fc.record({ from: port, to: port, via: tricky }, { requiredKeys: [] }),
  tricky,
);

describe('the zod-free common case', () => {
  it('accepts a node only where nodeSchema accepts it, with the same result', () => {
    let accepted = 0;
    fc.assert(
      fc.property(fc.oneof(node, mutated), (n) => {
        const fast = plainNode(n);
        if (fast === null) return;
        accepted++;
        const zod = nodeSchema.safeParse(n);
        expect(zod.success, JSON.stringify(n)).toBe(true);
        expect(isDeepStrictEqual(fast, zod.data)).toBe(true);
      }),
      { numRuns: 4000 },
    );
    // The property must not hold only because nothing got through.
    expect(accepted).toBeGreaterThan(400);
  });

  it('accepts an edge only where edgeSchema accepts it, with the same result', () => {
    fc.assert(
      fc.property(edge, (e) => {
        const fast = plainEdge(e);
        if (fast === null) return;
        const zod = edgeSchema.safeParse(e);
        expect(zod.success, JSON.stringify(e)).toBe(true);
        expect(isDeepStrictEqual(fast, zod.data)).toBe(true);
      }),
      { numRuns: 4000 },
    );
  });

  it('takes the common case itself: ordinary nodes and edges, with labels, colours and every kind of param', () => {
    const n = record([
      ['id', 'sphere1'],
      ['kind', 'sdf.sphere'],
      ['params', { radius: 1, size: [1, 2, 3], mode: 'xz', on: true }],
      ['position', { x: -10.5, y: 200 }],
      ['label', 'Ball <b>'],
      ['color', '#a0b0c0'],
    ]);
    expect(plainNode(n)).toEqual(nodeSchema.parse(n));
    // A copy, as zod's: editing the result leaves the input alone.
    expect(plainNode(n)).not.toBe(n);
    const e = { from: { node: 'sphere1', port: 'out' }, to: { node: 'out', port: 'shape' } };
    expect(plainEdge(e)).toEqual(e);
    // And leaves the rest to zod: a non-finite number, an unknown key, a bad name.
    expect(plainNode({ ...n, params: { radius: NaN } })).toBeNull();
    expect(plainNode({ ...n, extra: 1 })).toBeNull();
    expect(plainNode({ ...n, params: JSON.parse('{"__proto__": 1}') })).toBeNull();
    expect(plainEdge({ from: { node: 'a', port: 'Out' }, to: { node: 'b', port: 'shape' } })).toBeNull();
  });
});
