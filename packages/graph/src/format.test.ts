import { describe, expect, it } from 'vitest';
import { loadDocument, parseDocument, serializeDocument } from './format.js';
import { LIMITS, MAX_CONTAINERS } from './limits.js';
import { testCatalog } from './testing.js';
import type { SceneDocument } from './types.js';

const catalog = testCatalog();
const doc = (): SceneDocument => ({
  format: 'sdfgraph',
  version: 1,
  nodes: [
    { id: 's', kind: 'sdf.sphere', params: { radius: 1 }, position: { x: 0, y: 0 } },
    { id: 'out', kind: 'scene.output', params: {}, position: { x: 200, y: 0 } },
  ],
  edges: [{ from: { node: 's', port: 'out' }, to: { node: 'out', port: 'shape' } }],
  output: 'out',
});
const firstError = (r: ReturnType<typeof parseDocument>) => (r.ok ? null : r.errors[0]);

describe('parseDocument on hostile files', () => {
  it('accepts a byte order mark on text as on bytes, and quotes the file safely in JSON errors', () => {
    const text = serializeDocument(doc());
    expect(parseDocument(`\uFEFF${text}`, catalog).ok).toBe(true);
    expect(parseDocument(new TextEncoder().encode(`\uFEFF${text}`), catalog).ok).toBe(true);
    const twice = firstError(parseDocument(`\uFEFF\uFEFF${text}`, catalog))!;
    expect(twice.code).toBe('bad-json');
    expect(twice.message).toContain('\\ufeff');
    expect(twice.message).not.toMatch(/[\n\ufeff]/);
  });

  it('measures the size limit of text in UTF-8 bytes, before parsing', () => {
    const text = JSON.stringify(doc());
    const atLimit = text + ' '.repeat(LIMITS.fileBytes - text.length);
    expect(parseDocument(atLimit, catalog).ok).toBe(true);
    expect(firstError(parseDocument(`${atLimit} `, catalog))?.code).toBe('too-large');
    // 2.2 million "é" are fewer than 4 M characters but 4.4 MB of UTF-8
    expect(firstError(parseDocument(JSON.stringify({ ...doc(), name: 'é'.repeat(2_200_000) }), catalog))?.code).toBe(
      'too-large',
    );
    expect(firstError(parseDocument(JSON.stringify({ ...doc(), name: '🌀'.repeat(1_100_000) }), catalog))?.code).toBe(
      'too-large',
    );
  });

  it('reads a 4 MB file of one array quickly and without a path per element', () => {
    const base = JSON.stringify(doc());
    const count = Math.floor((LIMITS.fileBytes - base.length - 20) / 2);
    const text = base.replace('"output"', `"extra":[${'0,'.repeat(count - 1)}0],"output"`);
    expect(text.length).toBeGreaterThan(LIMITS.fileBytes - 100);
    // Timed against JSON.parse of the same text, so that a loaded machine slows both alike.
    let start = performance.now();
    JSON.parse(text);
    const parseMs = performance.now() - start;
    const heapBefore = process.memoryUsage().heapUsed;
    start = performance.now();
    const r = parseDocument(text, catalog);
    const ms = performance.now() - start;
    // Before: 1.6 to 2.4 s (about 15 JSON parses) and 340 to 490 MB of path strings; now about 1.5 parses
    // and 20 MB (scripts/benchParse.mjs).
    expect(ms).toBeLessThan(5 * parseMs + 250);
    expect(process.memoryUsage().heapUsed - heapBefore).toBeLessThan(100 * 1024 * 1024);
    expect(r.ok ? [] : r.errors.map((e) => e.message)).toEqual(['(document) has unknown field "extra".']);
  });

  it('refuses a file of more lists and objects than a valid scene can hold before parsing it', () => {
    const base = JSON.stringify(doc());
    const count = Math.floor((LIMITS.fileBytes - base.length - 20) / 3);
    const text = base.replace('"output"', `"extra":[${'{},'.repeat(count - 1)}{}],"output"`);
    expect(count).toBeGreaterThan(MAX_CONTAINERS);
    let start = performance.now();
    JSON.parse(text);
    const parseMs = performance.now() - start;
    start = performance.now();
    const r = parseDocument(text, catalog);
    const ms = performance.now() - start;
    // Before: JSON.parse and the checks of 1.4 million objects (about 1.3 parses); now a scan that stops
    // at the limit, a fraction of one parse.
    expect(ms).toBeLessThan(parseMs);
    expect(r).toMatchObject({ ok: false, errors: [{ code: 'too-complex', path: '(file)' }] });
    // Brackets inside strings are not containers: the same count of "{}" in a name is only too long.
    const inString = base.replace('"output"', `"name":"${'{}'.repeat(count)}","output"`);
    expect(firstError(parseDocument(inString, catalog))?.code).not.toBe('too-complex');
  });

  it('finds a prototype key deep in a large array, with its path', () => {
    const items = Array.from({ length: 100_000 }, () => ({ a: [1, 2] }));
    const text = JSON.stringify({ ...doc(), extra: items }).replace('{"a":[1,2]}]', '{"a":[1,{"__proto__":0}]}]');
    expect(firstError(parseDocument(text, catalog))).toMatchObject({
      code: 'forbidden-key',
      path: 'extra[99999].a[1].__proto__',
    });
    const shared = { a: 1 };
    const code = { ...doc(), extra: [shared, shared, JSON.parse('{"deep":{"constructor":1}}')] };
    expect(loadDocument(code, catalog)).toMatchObject({
      ok: false,
      errors: [{ code: 'forbidden-key', path: 'extra[2].deep.constructor' }],
    });
  });

  it('writes prototype-key paths unambiguously, whatever the keys on the way', () => {
    const text = JSON.stringify(doc()).replace('"output"', '"render":{"a b":{"__proto__":1}},"output"');
    expect(firstError(parseDocument(text, catalog))).toMatchObject({
      code: 'forbidden-key',
      path: 'render["a b"].__proto__',
    });
  });
});

describe('loadDocument on values built in code', () => {
  it('checks a document that refers back to itself once per object, quickly', () => {
    const loop = doc() as SceneDocument & { extra?: unknown };
    loop.nodes[0].params.self = loop as never;
    const start = performance.now();
    const r = loadDocument(loop, catalog);
    // it used to walk the loop until two million visits (32 s)
    expect(performance.now() - start).toBeLessThan(2000);
    expect(r.ok).toBe(false);
  });

  it('reports a throwing getter as unreadable', () => {
    const hostile = Object.defineProperty(doc(), 'format', {
      enumerable: true,
      get: () => {
        throw new Error('no');
      },
    });
    expect(loadDocument(hostile, catalog)).toMatchObject({
      ok: false,
      errors: [{ code: 'unreadable', path: '(document)' }],
    });
  });
});
