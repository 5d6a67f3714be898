import { describe, expect, it } from 'vitest';
import { parseDocument, serializeDocument } from './format.js';
import { migrateDocument } from './migrate.js';
import { testCatalog } from './testing.js';
import type { SceneDocument } from './types.js';
import { validateGraph } from './validate.js';

const catalog = testCatalog();
const base = (): SceneDocument => ({
  format: 'sdfgraph',
  version: 1,
  nodes: [
    { id: 's', kind: 'sdf.sphere', params: { radius: 1 }, position: { x: 0, y: 0 } },
    { id: 'b', kind: 'sdf.box', params: { size: [1, 1, 1] }, position: { x: 0, y: 100 } },
    { id: 'u', kind: 'op.union', params: {}, position: { x: 200, y: 0 } },
    { id: 'out', kind: 'scene.output', params: {}, position: { x: 400, y: 0 } },
  ],
  edges: [
    { from: { node: 's', port: 'out' }, to: { node: 'u', port: 'a' } },
    { from: { node: 'b', port: 'out' }, to: { node: 'u', port: 'b' } },
    { from: { node: 'u', port: 'out' }, to: { node: 'out', port: 'shape' } },
  ],
  output: 'out',
});

const codes = (input: unknown) => {
  const r = validateGraph(input, catalog);
  return r.ok ? [] : r.errors.map((e) => e.code);
};

describe('validateGraph', () => {
  it('accepts a valid document', () => {
    expect(validateGraph(base(), catalog).ok).toBe(true);
  });

  it('reports every semantic problem at once, each with a path and node id', () => {
    const doc = base();
    doc.nodes.push({ id: 'x', kind: 'sdf.nope', params: {}, position: { x: 0, y: 0 } });
    doc.nodes[0].params = { radius: 500, extra: 1 };
    doc.nodes[1].params = {};
    doc.edges.push({ from: { node: 'ghost', port: 'out' }, to: { node: 'u', port: 'a' } });
    doc.edges.push({ from: { node: 's', port: 'out' }, to: { node: 'u', port: 'a' } });
    const r = validateGraph(doc, catalog);
    expect(r.ok).toBe(false);
    if (r.ok) return;
    const byCode = Object.fromEntries(r.errors.map((e) => [e.code, e]));
    expect(Object.keys(byCode).sort()).toEqual(
      ['bad-param', 'dangling-edge', 'missing-param', 'multiple-edges', 'unknown-kind', 'unknown-param'].sort(),
    );
    expect(byCode['bad-param']).toMatchObject({ path: 'nodes[0].params.radius', nodeId: 's' });
    expect(byCode['bad-param'].message).toContain('between 0.001 and 100');
    expect(byCode['unknown-kind'].message).toBe('Node "x" has unknown kind "sdf.nope".');
    expect(byCode['missing-param']).toMatchObject({ nodeId: 'b' });
  });

  it('rejects non-finite and huge numbers with the JSON path', () => {
    const doc = base() as unknown as {
      nodes: { params: Record<string, unknown>; position: Record<string, unknown> }[];
    };
    doc.nodes[0].params.radius = Number.NaN;
    doc.nodes[1].position.x = 1e300;
    const r = validateGraph(doc, catalog);
    expect(r.ok).toBe(false);
    if (r.ok) return;
    expect(r.errors.map((e) => e.path)).toEqual(
      expect.arrayContaining(['nodes[0].params.radius', 'nodes[1].position.x']),
    );
    expect(r.errors.find((e) => e.path === 'nodes[0].params.radius')!.message).toContain('finite');
    expect(r.errors[0].nodeId).toBe('s');
  });

  it('finds type mismatches, bad ports, self edges and cycles', () => {
    const doc = base();
    doc.nodes.push({ id: 'n', kind: 'value.number', params: { value: 2 }, position: { x: 0, y: 0 } });
    doc.nodes.push({ id: 'u2', kind: 'op.union', params: {}, position: { x: 0, y: 0 } });
    doc.edges.push({ from: { node: 'n', port: 'out' }, to: { node: 'u2', port: 'a' } }); // float into sdf
    doc.edges.push({ from: { node: 's', port: 'out' }, to: { node: 'u2', port: 'zzz' } });
    doc.edges.push({ from: { node: 'u2', port: 'out' }, to: { node: 'u2', port: 'b' } });
    expect(codes(doc).sort()).toEqual(['bad-port', 'self-edge', 'type-mismatch']);
    const cyc = base();
    cyc.nodes.push({ id: 'u3', kind: 'op.union', params: {}, position: { x: 0, y: 0 } });
    cyc.edges = [
      { from: { node: 'u', port: 'out' }, to: { node: 'u3', port: 'a' } },
      { from: { node: 'u3', port: 'out' }, to: { node: 'u', port: 'a' } },
    ];
    const r = validateGraph(cyc, catalog);
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.errors.find((e) => e.code === 'cycle')!.message).toMatch(/cycle through "u", "u3"/);
  });

  it('checks value types per param kind', () => {
    const doc = base();
    doc.nodes.push({
      id: 'm',
      kind: 'fractal.menger',
      params: { iterations: 2.5, mode: 'c', flag: 1 as never },
      position: { x: 0, y: 0 },
    });
    const r = validateGraph(doc, catalog);
    expect(r.ok).toBe(false);
    if (r.ok) return;
    const msgs = r.errors.map((e) => e.message).join('\n');
    expect(msgs).toContain('"iterations" must be a whole number');
    expect(msgs).toContain('"mode" must be one of "a", "b"');
    expect(msgs).toContain('"flag" must be true or false');
  });

  it('enforces size limits', () => {
    const doc = base();
    doc.nodes[0].label = 'x'.repeat(201);
    expect(codes(doc)).toEqual(['schema']);
    const many = {
      ...base(),
      nodes: Array.from({ length: 5001 }, (_, i) => ({
        id: `n${i}`,
        kind: 'sdf.sphere',
        params: { radius: 1 },
        position: { x: 0, y: 0 },
      })),
    };
    const r = validateGraph(many, catalog);
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.errors[0].message).toContain('at most 5000 nodes');
  });

  it('requires exactly one output node of the right kind', () => {
    expect(codes({ ...base(), output: 's' })).toEqual(['bad-output']);
    expect(codes({ ...base(), output: 'zz' })).toEqual(['no-output']);
  });
});

describe('parseDocument', () => {
  it('round-trips through serializeDocument, which writes the current version (2)', () => {
    const r = parseDocument(serializeDocument(base()), catalog);
    expect(r.ok && r.value).toEqual({ ...base(), version: 2 });
  });

  it('explains broken files', () => {
    const bad = (input: string | Uint8Array) => {
      const r = parseDocument(input, catalog);
      return r.ok ? '' : r.errors[0].message;
    };
    expect(bad('{"format": "sdfgraph", ')).toMatch(/^The file is not valid JSON/);
    expect(bad(new Uint8Array([0x7b, 0xff, 0xfe, 0x7d]))).toBe('The file is not valid UTF-8 text.');
    expect(bad('[1,2]')).toBe('A scene file must hold a JSON object.');
    expect(bad('{"format":"other"}')).toMatch(/not an sdfgraph scene/);
    expect(bad(JSON.stringify({ ...base(), version: 7 }))).toMatch(/newer sdfgraph \(format version 7\)/);
    expect(bad('x'.repeat(5 * 1024 * 1024))).toMatch(/larger than 4 MB/);
  });

  it('does not let __proto__ keys reach objects', () => {
    const text = serializeDocument(base()).replace('"radius": 1', '"radius": 1, "__proto__": {"polluted": true}');
    const r = parseDocument(text, catalog);
    expect(r.ok).toBe(false);
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
  });
});

describe('migrateDocument', () => {
  it('applies each step in order and stamps the version', () => {
    const steps = {
      1: (d: Record<string, unknown>) => ({ ...d, a: 1 }),
      2: (d: Record<string, unknown>) => ({ ...d, b: (d.a as number) + 1 }),
    };
    const r = migrateDocument({ version: 1 }, steps, 3);
    expect(r).toEqual({ ok: true, doc: { version: 3, a: 1, b: 2 } });
  });
  it('refuses newer versions and missing steps', () => {
    expect(migrateDocument({ version: 4 }, {}, 3).ok).toBe(false);
    const r = migrateDocument({ version: 1 }, {}, 2);
    expect(!r.ok && r.error.code).toBe('no-migration');
  });
});

describe('validateGraph on hostile documents', () => {
  const edge = (from: string, to: string, port: string) => ({
    from: { node: from, port: 'out' },
    to: { node: to, port },
  });
  const errorsOf = (input: unknown) => {
    const r = validateGraph(input, catalog);
    return r.ok ? [] : r.errors;
  };

  it('caps the diagnostics and says so', () => {
    const semantic = errorsOf({
      ...base(),
      edges: Array.from({ length: 20000 }, (_, i) => edge(`ghost${i}`, 'u', 'a')),
    });
    const broken = errorsOf({
      ...base(),
      edges: Array.from({ length: 20000 }, () => ({ from: 1, to: { node: '', port: 'X' } })),
    });
    for (const errors of [semantic, broken]) {
      expect(errors).toHaveLength(201);
      expect(errors[200]).toMatchObject({ code: 'too-many-problems', path: '(document)' });
      expect(errors[200].message).toMatch(/^Only the first 200 problems are listed/);
    }
  });

  it('refuses graphs deeper than the limit, naming the deepest node', () => {
    const chain = (length: number) => {
      const doc = base();
      doc.edges = [];
      let prev = 's';
      for (let i = 0; i < length - 2; i++) {
        doc.nodes.push({ id: `c${i}`, kind: 'op.unionN', params: {}, position: { x: 0, y: 0 } });
        doc.edges.push(edge(prev, `c${i}`, 'shapes'));
        prev = `c${i}`;
      }
      doc.edges.push(edge(prev, 'out', 'shape'));
      return doc;
    };
    expect(errorsOf(chain(500))).toEqual([]);
    const [e] = errorsOf(chain(501));
    expect(e).toMatchObject({ code: 'too-deep', path: 'nodes[3]', nodeId: 'out' });
    expect(e.message).toBe(
      'The graph is too deep: node "out" ends a chain of 501 connected nodes, and at most 500 are allowed.',
    );
  });

  it('writes messages a user can read for bad keys, long keys, control characters and wrong types', () => {
    // eslint-disable-next-line @typescript-eslint/no-explicit-any -- the test writes bad values anywhere in the document
    const doc = base() as unknown as Record<string, any>;
    doc.nodes[0].params = { radius: 1, Radius: 2 };
    doc.nodes[1].params['x'.repeat(100)] = 1;
    doc['k'.repeat(1000)] = 1;
    doc.nodes[2] = [];
    const errors = errorsOf(doc);
    const at = (path: string) => errors.find((e) => e.path === path)!.message;
    expect(at('nodes[0].params')).toBe(
      'Node "s": nodes[0].params has an invalid param name "Radius": a name starts with a lowercase letter and holds only letters and digits.',
    );
    expect(at('nodes[1].params')).toMatch(/invalid param name "x{64}…": a name is at most 64 characters long\.$/);
    expect(at('(document)')).toMatch(/^\(document\) has unknown field "k{64}…"\.$/);
    expect(at('nodes[2]')).toBe('nodes[2] must be an object (found array).');
    const kind = base();
    kind.nodes[0].kind = 'line\nbreak';
    expect(errorsOf(kind)[0].message).toBe('Node "s" has unknown kind "line\\nbreak".');
  });

  it('reports a value that throws when read instead of throwing', () => {
    const doc = Object.defineProperty(base(), 'nodes', {
      enumerable: true,
      get: () => {
        throw new Error('no access');
      },
    });
    expect(errorsOf(doc)).toEqual([
      {
        severity: 'error',
        code: 'unreadable',
        path: '(document)',
        message: 'The document could not be read: reading it failed with "no access".',
      },
    ]);
  });
});
