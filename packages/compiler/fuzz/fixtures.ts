import { mkdirSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { types } from 'node:util';
import type { FuzzCase, FuzzInput } from './cases.js';

/*
 * Failing cases saved as files under tests/fixtures/fuzz/ and replayed by the vitest fuzz suite, so a
 * bug found once stays fixed. Text is stored as is, bytes as base64, and objects as a flat table of
 * values, which keeps what JSON cannot: NaN, undefined, holes, shared and cyclic references, 10^5-deep
 * nesting (no recursion), null prototypes, Dates, Maps, throwing getters and proxies.
 */

/** One saved case. */
export interface Fixture {
  note: string;
  fault: string;
  /** Where it came from, to regenerate it with the generator of that time. */
  seed: number | null;
  index: number | null;
  /** What went wrong when it was saved. */
  problems: string[];
  expect?: FuzzCase['expect'];
  throwsOnRead?: boolean;
  input: { type: 'text'; text: string } | { type: 'bytes'; base64: string } | { type: 'object'; table: Entry[] };
}

/** An encoded value; containers refer to other entries by index, entry 0 is the root. */
type Entry =
  | ['json', string | number | boolean | null]
  | ['number', 'NaN' | 'Infinity' | '-Infinity' | '-0']
  | ['undefined']
  | ['bigint', string]
  | ['symbol', string]
  | ['function']
  | ['date', number]
  | ['map', [number, number][]]
  | ['set', number[]]
  | ['typed', string, number[]]
  | ['boxed', number]
  | ['proxy-that-throws']
  | ['array', number, [number, number][]]
  | ['object', 'plain' | 'null', [string, number | 'throwing-getter'][], boolean];

/** Encodes any value as a flat table (iteratively: depth costs no stack). */
export function encodeValue(root: unknown): Entry[] {
  const table: Entry[] = [];
  const ids = new Map<unknown, number>();
  const queue: unknown[] = [];
  const ref = (v: unknown): number => {
    const isRef = (v !== null && typeof v === 'object') || typeof v === 'function';
    if (isRef && ids.has(v)) return ids.get(v)!;
    const id = table.length;
    table.push(['undefined']);
    if (isRef) ids.set(v, id);
    queue.push(id, v);
    return id;
  };
  ref(root);
  while (queue.length > 0) {
    const v = queue.pop();
    const id = queue.pop() as number;
    table[id] = entryOf(v, ref);
  }
  return table;
}

function entryOf(v: unknown, ref: (v: unknown) => number): Entry {
  if (v === undefined) return ['undefined'];
  if (typeof v === 'number' && (!Number.isFinite(v) || Object.is(v, -0)))
    return ['number', Object.is(v, -0) ? '-0' : (String(v) as 'NaN')];
  if (v === null || typeof v === 'string' || typeof v === 'number' || typeof v === 'boolean') return ['json', v];
  if (typeof v === 'bigint') return ['bigint', v.toString()];
  if (typeof v === 'symbol') return ['symbol', v.description ?? ''];
  if (typeof v === 'function') return ['function'];
  if (types.isProxy(v)) return ['proxy-that-throws'];
  if (v instanceof Date) return ['date', v.getTime()];
  if (v instanceof Map) return ['map', [...v].map(([k, x]): [number, number] => [ref(k), ref(x)])];
  if (v instanceof Set) return ['set', [...v].map(ref)];
  if (ArrayBuffer.isView(v))
    return ['typed', v.constructor.name, Array.from(v as unknown as ArrayLike<number>, Number)];
  if (v instanceof Number || v instanceof String || v instanceof Boolean) return ['boxed', ref(v.valueOf())];
  const own = Object.getOwnPropertyDescriptors(v);
  if (Array.isArray(v))
    return [
      'array',
      v.length,
      Object.keys(v)
        .filter((k) => /^\d+$/.test(k))
        .map((k): [number, number] => [Number(k), ref(own[k].value)]),
    ];
  const entries = Object.keys(own)
    .filter((k) => own[k].enumerable)
    .map((k): [string, number | 'throwing-getter'] => [k, own[k].get ? 'throwing-getter' : ref(own[k].value)]);
  return ['object', Object.getPrototypeOf(v) === null ? 'null' : 'plain', entries, Object.isFrozen(v)];
}

/** Rebuilds a value from its table. */
export function decodeValue(table: Entry[]): unknown {
  const values: unknown[] = table.map((e) => {
    switch (e[0]) {
      case 'json':
        return e[1];
      case 'number':
        return e[1] === '-0' ? -0 : Number(e[1]);
      case 'undefined':
        return undefined;
      case 'bigint':
        return BigInt(e[1]);
      case 'symbol':
        return Symbol(e[1]);
      case 'function':
        return () => undefined;
      case 'date':
        return new Date(e[1]);
      case 'map':
        return new Map();
      case 'set':
        return new Set();
      case 'typed':
        return new ((globalThis as unknown as Record<string, new (a: number[]) => unknown>)[e[1]] ?? Float64Array)(
          e[2],
        );
      case 'boxed':
        return undefined; // filled below, once its primitive exists
      case 'proxy-that-throws':
        return new Proxy(
          {},
          {
            get() {
              throw new Error('proxy get');
            },
          },
        );
      case 'array':
        return new Array(e[1]);
      case 'object':
        return e[1] === 'null' ? Object.create(null) : {};
    }
  });
  table.forEach((e, i) => e[0] === 'boxed' && (values[i] = Object(values[e[1]])));
  table.forEach((e, i) => {
    const v = values[i];
    if (e[0] === 'map') for (const [k, x] of e[1]) (v as Map<unknown, unknown>).set(values[k], values[x]);
    else if (e[0] === 'set') for (const x of e[1]) (v as Set<unknown>).add(values[x]);
    else if (e[0] === 'array') for (const [k, x] of e[2]) (v as unknown[])[k] = values[x];
    else if (e[0] === 'object') fill(v as object, e[2], values);
  });
  // Freeze last: a frozen object's children must be filled in first.
  table.forEach((e, i) => e[0] === 'object' && e[3] && Object.freeze(values[i]));
  return values[0];
}

/** Sets own properties by definition, so a `__proto__` key stays an own key (as JSON.parse makes it). */
function fill(v: object, entries: [string, number | 'throwing-getter'][], values: unknown[]): void {
  for (const [k, x] of entries) {
    const reading = () => {
      throw new Error(`reading "${k}" is not allowed`);
    };
    const property = x === 'throwing-getter' ? { get: reading } : { value: values[x], writable: true };
    Object.defineProperty(v, k, { ...property, enumerable: true, configurable: true });
  }
}

function encodeInput(input: FuzzInput): Fixture['input'] {
  if (input.type === 'text') return { type: 'text', text: input.text };
  if (input.type === 'bytes') return { type: 'bytes', base64: Buffer.from(input.bytes).toString('base64') };
  return { type: 'object', table: encodeValue(input.value) };
}

/** The case a fixture holds. */
export function fixtureCase(f: Fixture): FuzzCase {
  const input: FuzzInput =
    f.input.type === 'text'
      ? { type: 'text', text: f.input.text }
      : f.input.type === 'bytes'
        ? { type: 'bytes', bytes: new Uint8Array(Buffer.from(f.input.base64, 'base64')) }
        : { type: 'object', value: decodeValue(f.input.table) };
  return {
    fault: f.fault,
    note: f.note,
    input,
    ...(f.expect ? { expect: f.expect } : {}),
    ...(f.throwsOnRead ? { throwsOnRead: true } : {}),
  };
}

/** Writes a case as `<dir>/<name>.json`; returns the file. */
export function saveFixture(
  dir: string,
  name: string,
  c: FuzzCase,
  origin: { seed: number | null; index: number | null; problems: string[] },
): string {
  mkdirSync(dir, { recursive: true });
  const fixture: Fixture = {
    note: c.note,
    fault: c.fault,
    ...origin,
    ...(c.expect ? { expect: c.expect } : {}),
    ...(c.throwsOnRead ? { throwsOnRead: true } : {}),
    input: encodeInput(c.input),
  };
  const file = join(dir, `${name}.json`);
  writeFileSync(file, JSON.stringify(fixture, null, 1) + '\n');
  return file;
}

/** Every fixture file in `dir` (none when it does not exist). */
export function fixtureFiles(dir: string): string[] {
  try {
    return readdirSync(dir)
      .filter((f) => f.endsWith('.json'))
      .sort()
      .map((f) => join(dir, f));
  } catch {
    return [];
  }
}

/** Reads one fixture file. */
export const readFixture = (file: string): Fixture => JSON.parse(readFileSync(file, 'utf8')) as Fixture;
