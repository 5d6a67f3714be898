import { describe, expect, it } from 'vitest';
import { checkEdit } from './editCheck.js';
import { parseDocument, serializeDocument } from './format.js';
import { testCatalog } from './testing.js';
import type { SceneDocument } from './types.js';

const catalog = testCatalog();
const base = (): SceneDocument => ({
  format: 'sdfgraph',
  version: 1,
  nodes: [
    { id: 's', kind: 'sdf.sphere', params: { radius: 1 }, position: { x: 0, y: 0 } },
    { id: 'b', kind: 'sdf.box', params: { size: [1, 1, 1] }, position: { x: 0, y: 100 } },
    { id: 'out', kind: 'scene.output', params: {}, position: { x: 400, y: 0 } },
  ],
  edges: [{ from: { node: 's', port: 'out' }, to: { node: 'out', port: 'shape' } }],
  output: 'out',
});

/** What a file holding `doc` gets: the first problem's path and message. */
const asFile = (doc: SceneDocument) => {
  const r = parseDocument(serializeDocument(doc), catalog);
  return r.ok ? [] : r.errors.map((d) => [d.path, d.message]);
};
const asEdit = (doc: SceneDocument, touched: string[] = []) =>
  checkEdit(doc, catalog, touched).map((d) => [d.path, d.message]);

describe('checkEdit', () => {
  it('refuses a render option out of the format range, with the message a file gets', () => {
    const doc = { ...base(), render: { maxDistance: 5_000_000 } };
    const problems = asEdit(doc);
    expect(problems).toHaveLength(1);
    expect(problems[0][0]).toBe('render.maxDistance');
    // The render block's ranges belong to the schema (being tightened beside this work): same words as a file's.
    expect(problems[0][1]).toMatch(/^render\.maxDistance must be .*(1000000|10000)/);
    expect(problems).toEqual(asFile(doc));
  });

  it('refuses a camera too far out (the view after about 28 wheel ticks)', () => {
    const doc = {
      ...base(),
      camera: { eye: [7_900_000, 1, 1] as [number, number, number], target: [0, 0, 0] as [number, number, number] },
    };
    expect(asEdit(doc)).toEqual([['camera.eye[0]', 'camera.eye[0] must be between -1000000 and 1000000.']]);
    expect(asEdit(doc)).toEqual(asFile(doc));
  });

  it('checks the touched nodes at their real paths, and only those', () => {
    const doc = base();
    doc.nodes[1] = { ...doc.nodes[1], params: { size: [1, 2e6, 1] } };
    const expected = asFile(doc);
    expect(expected[0][0]).toBe('nodes[1].params.size[1]');
    expect(asEdit(doc, ['b'])).toEqual(expected);
    // The edit that did not touch the box does not pay for checking it.
    expect(asEdit(doc, ['s'])).toEqual([]);
  });

  it('accepts a valid document', () => {
    expect(asEdit({ ...base(), name: 'ok', render: { maxDistance: 100 } }, ['s', 'b'])).toEqual([]);
  });
});
