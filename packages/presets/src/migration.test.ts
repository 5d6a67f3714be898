import { readdirSync, readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { parseDocument, serializeDocument, type SceneDocument } from '@sdfgraph/graph';
import { CATALOG, compileGraph } from '@sdfgraph/compiler';

/**
 * Every preset as version 1 wrote it (fixtures/v1: the scene files of commit 5163f29, before format
 * version 2) still opens: migrated to version 2, with the same nodes and edges, and compiles cleanly.
 */
const dir = new URL('../fixtures/v1/', import.meta.url);
const files = readdirSync(dir).filter((f) => f.endsWith('.sdfgraph.json'));

describe.each(files)('version 1 file %s', (file) => {
  const text = readFileSync(new URL(file, dir), 'utf8');
  const v1 = JSON.parse(text) as SceneDocument;

  it('opens as version 2 with the same graph, and compiles', () => {
    expect(v1.version).toBe(1);
    const r = parseDocument(text, CATALOG);
    if (!r.ok) throw new Error(r.errors.map((e) => `${e.path}: ${e.message}`).join('\n'));
    const doc = r.value;
    expect(doc.version).toBe(2);
    expect(doc.nodes.map((n) => `${n.id}:${n.kind}`)).toEqual(v1.nodes.map((n) => `${n.id}:${n.kind}`));
    expect(doc.edges).toEqual(v1.edges);
    // Every v1 param keeps its value (the migration only adds).
    for (const [i, n] of v1.nodes.entries()) expect(doc.nodes[i].params).toMatchObject(n.params);
    expect(compileGraph(doc, { target: 'snippet' }).diagnostics.filter((d) => d.severity === 'error')).toEqual([]);
    const again = parseDocument(serializeDocument(doc), CATALOG);
    expect(again.ok && serializeDocument(again.value)).toBe(serializeDocument(doc));
  });
});
