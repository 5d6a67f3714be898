import { describe, expect, it, vi } from 'vitest';
import { CATALOG } from '@sdfgraph/compiler';
import { createDocumentStore } from './documentStore';
import { emptyScene, NEW_SCENE_RENDER } from '../defaultScene';
import { extractFragment } from './fragment';
import { LIMITS, parseDocument, serializeDocument } from '@sdfgraph/graph';
import { largeScene } from './testScenes';

const fresh = () => createDocumentStore(emptyScene(), CATALOG);

// Every edit must go through the pure operations of @sdfgraph/graph (the store's contract): each op the
// store imports is wrapped so a test can see which ones an action called.
const opCalls = vi.hoisted(() => [] as string[]);
vi.mock('@sdfgraph/graph', async (importOriginal) => {
  const real = await importOriginal<typeof import('@sdfgraph/graph')>();
  const traced = <F extends (...args: never[]) => unknown>(name: string, f: F) =>
    ((...args: Parameters<F>) => (opCalls.push(name), f(...args))) as F;
  return {
    ...real,
    setLabel: traced('setLabel', real.setLabel),
    setName: traced('setName', real.setName),
    setCamera: traced('setCamera', real.setCamera),
    setRenderOption: traced('setRenderOption', real.setRenderOption),
    clearRenderOptions: traced('clearRenderOptions', real.clearRenderOptions),
  };
});

describe('document store', () => {
  it('adds, connects and removes nodes through the graph ops', () => {
    const s = fresh();
    const r = s.getState().addNode('sdf.sphere', { x: 0, y: 0 });
    expect(r).toEqual({ id: 'sphere1' });
    expect(s.getState().selection).toEqual(['sphere1']);
    expect(s.getState().connect({ node: 'sphere1', port: 'out' }, { node: 'output', port: 'shape' })).toBeNull();
    expect(s.getState().doc.edges).toHaveLength(1);
    s.getState().removeNodes(['sphere1', 'output']);
    expect(s.getState().doc.nodes.map((n) => n.id)).toEqual(['output']);
    expect(s.getState().doc.edges).toHaveLength(0);
  });

  it('refuses a connection between incompatible ports with the reason', () => {
    const s = fresh();
    s.getState().addNode('sdf.sphere', { x: 0, y: 0 });
    s.getState().addNode('value.number', { x: 0, y: 0 });
    const reason = s.getState().connect({ node: 'sphere1', port: 'out' }, { node: 'sphere1', port: 'radius' });
    expect(reason).toMatch(/itself/);
    const typed = s.getState().connect({ node: 'sphere1', port: 'out' }, { node: 'number1', port: 'value' });
    expect(typed).toMatch(/outputs sdf/);
    expect(s.getState().doc.edges).toHaveLength(0);
  });

  it('makes one undo entry per action and ignores selection changes', () => {
    const s = fresh();
    const start = s.getState().doc;
    s.getState().addNode('sdf.sphere', { x: 0, y: 0 });
    s.getState().select([]);
    s.getState().select(['sphere1']);
    expect(s.temporal.getState().pastStates).toHaveLength(1);
    s.getState().undo();
    expect(s.getState().doc).toBe(start);
    expect(s.getState().selection).toEqual([]);
    s.getState().redo();
    expect(s.getState().doc.nodes).toHaveLength(2);
  });

  it('records a whole slider drag as a single history entry', () => {
    const s = fresh();
    s.getState().addNode('sdf.sphere', { x: 0, y: 0 });
    const before = s.getState().doc;
    const entries = s.temporal.getState().pastStates.length;
    s.getState().beginGesture();
    for (let i = 1; i <= 50; i++) expect(s.getState().setParam('sphere1', 'radius', 1 + i / 100)).toBeNull();
    s.getState().endGesture();
    expect(s.temporal.getState().pastStates).toHaveLength(entries + 1);
    expect(s.getState().doc.nodes[1].params.radius).toBeCloseTo(1.5);
    s.getState().undo();
    expect(s.getState().doc).toBe(before);
    s.getState().redo();
    expect(s.getState().doc.nodes[1].params.radius).toBeCloseTo(1.5);
  });

  it('adds no history entry for a gesture that changed nothing', () => {
    const s = fresh();
    s.getState().beginGesture();
    s.getState().endGesture();
    expect(s.temporal.getState().pastStates).toHaveLength(0);
  });

  it('refuses out-of-range params', () => {
    const s = fresh();
    s.getState().addNode('sdf.sphere', { x: 0, y: 0 });
    expect(s.getState().setParam('sphere1', 'radius', -5)).toMatch(/between/);
  });

  it('deletes the selection but keeps the Scene Output', () => {
    const s = fresh();
    s.getState().addNode('sdf.sphere', { x: 0, y: 0 });
    s.getState().selectAll();
    s.getState().deleteSelection();
    expect(s.getState().doc.nodes.map((n) => n.id)).toEqual(['output']);
  });

  it('pastes a fragment with fresh ids and its internal edges', () => {
    const s = fresh();
    s.getState().addNode('sdf.sphere', { x: 0, y: 0 });
    s.getState().addNode('domain.translate', { x: 100, y: 0 });
    s.getState().connect({ node: 'sphere1', port: 'out' }, { node: 'translate1', port: 'shape' });
    const frag = extractFragment(s.getState().doc, ['sphere1', 'translate1', 'output']);
    expect(frag.nodes.map((n) => n.id)).toEqual(['sphere1', 'translate1']);
    const ids = s.getState().insertFragment(frag, { x: 20, y: 20 });
    expect(ids).toBeInstanceOf(Map);
    expect([...(ids as Map<string, string>).values()]).toEqual(['sphere2', 'translate2']);
    expect(s.getState().doc.edges.some((e) => e.from.node === 'sphere2' && e.to.node === 'translate2')).toBe(true);
    expect(s.getState().selection).toEqual(['sphere2', 'translate2']);
  });

  it('refuses to paste invalid nodes', () => {
    const s = fresh();
    const r = s.getState().insertFragment(
      {
        format: 'sdfgraph-fragment',
        version: 1,
        nodes: [{ id: 'x', kind: 'sdf.nope', params: {}, position: { x: 0, y: 0 } }],
        edges: [],
      },
      { x: 0, y: 0 },
    );
    expect(typeof r).toBe('string');
    expect(s.getState().doc.nodes).toHaveLength(1);
  });

  it('replaces the document undoably, or as a fresh start', () => {
    const s = fresh();
    const other = { ...emptyScene(), name: 'Other' };
    s.getState().replaceDocument(other);
    expect(s.getState().doc.name).toBe('Other');
    s.getState().undo();
    expect(s.getState().doc.name).toBe('Untitled');
    s.getState().replaceDocument(other, { undoable: false });
    expect(s.temporal.getState().pastStates).toHaveLength(0);
  });

  it('sets and clears the label, name, camera and render options', () => {
    const s = fresh();
    s.getState().setLabel('output', '<b>hi</b>');
    expect(s.getState().doc.nodes[0].label).toBe('<b>hi</b>');
    s.getState().setLabel('output', '');
    expect('label' in s.getState().doc.nodes[0]).toBe(false);
    s.getState().setCamera({ eye: [1, 2, 3], target: [0, 0, 0] });
    expect(s.getState().doc.camera?.eye).toEqual([1, 2, 3]);
    s.getState().setRenderOption('maxSteps', 64);
    expect(s.getState().doc.render).toEqual({ ...NEW_SCENE_RENDER, maxSteps: 64 });
    s.getState().clearRenderOptions();
    expect('render' in s.getState().doc).toBe(false);
    s.getState().setName('');
    expect('name' in s.getState().doc).toBe(false);
  });

  it('routes label, name, camera and render option edits through the graph operations', () => {
    const s = fresh();
    opCalls.length = 0;
    s.getState().setLabel('output', 'Out');
    s.getState().setName('Arch');
    s.getState().setCamera({ eye: [1, 2, 3], target: [0, 0, 0] });
    s.getState().setRenderOption('maxSteps', 64);
    s.getState().clearRenderOptions();
    expect(opCalls).toEqual(['setLabel', 'setName', 'setCamera', 'setRenderOption', 'clearRenderOptions']);
    expect(s.getState().setLabel('nope', 'x')).toBe('No node "nope".');
  });

  it("cuts labels and names at the format's limits", () => {
    const s = fresh();
    s.getState().setLabel('output', 'x'.repeat(LIMITS.labelLength + 5));
    s.getState().setName('y'.repeat(LIMITS.nameLength + 5));
    expect(s.getState().doc.nodes[0].label).toHaveLength(LIMITS.labelLength);
    expect(s.getState().doc.name).toHaveLength(LIMITS.nameLength);
  });

  // Issue 17, item 1: the editor held values its own validator refused, and lost the scene on reload.
  describe('never holds a document that a file could not hold', () => {
    const opensAsFile = (s: ReturnType<typeof fresh>) => parseDocument(serializeDocument(s.getState().doc), CATALOG).ok;

    it("refuses Max distance 5000000 with the format's message and keeps the old value", () => {
      const s = fresh();
      expect(s.getState().setRenderOption('maxDistance', 100)).toBeNull();
      const before = s.getState().doc;
      expect(s.getState().setRenderOption('maxDistance', 5_000_000)).toMatch(/^render\.maxDistance must be /);
      expect(s.getState().doc).toBe(before);
      expect(s.getState().doc.render).toEqual({ ...NEW_SCENE_RENDER, maxDistance: 100 });
      expect(opensAsFile(s)).toBe(true);
    });

    it('refuses a scene camera about 7.9e6 out (Use view as scene camera after 28 wheel ticks)', () => {
      const s = fresh();
      const reason = s
        .getState()
        .setCamera({ eye: [0, 3_400_000, 7_900_000], target: [0, 0, 0], up: [0, 1, 0], fov: 45 });
      expect(reason).toBe('camera.eye[1] must be between -1000000 and 1000000.');
      expect(s.getState().doc.camera).toBeUndefined();
      expect(s.temporal.getState().pastStates).toHaveLength(0);
    });

    it('keeps dragged nodes inside the number range and ignores positions that are not numbers', () => {
      const s = fresh();
      s.getState().addNode('sdf.sphere', { x: 0, y: 0 });
      s.getState().moveNodes(new Map([['sphere1', { x: 3e6, y: Number.NaN }]]));
      expect(s.getState().doc.nodes[1].position).toEqual({ x: 1e6, y: 0 });
      expect(opensAsFile(s)).toBe(true);
    });

    it('refuses a paste that would take the scene over the file size', () => {
      // 3.7 MB in 3,002 nodes (labels of three-byte characters): room for nodes, not for bytes.
      const doc = largeScene(3000, '€'.repeat(200));
      const s = createDocumentStore(doc, CATALOG);
      const frag = extractFragment(doc, ['sphere1', 'sphere2']);
      frag.nodes = frag.nodes.map((n) => ({ ...n, label: '€'.repeat(200) }));
      expect(s.getState().insertFragment(frag, { x: 0, y: 0 })).toBeInstanceOf(Map);
      // 900 nodes of about 700 bytes each: 0.6 MB more.
      const many = { ...frag, nodes: Array.from({ length: 900 }, (_, i) => ({ ...frag.nodes[0], id: `n${i}` })) };
      const before = s.getState().doc;
      expect(s.getState().insertFragment(many, { x: 0, y: 0 })).toMatch(
        /^The paste was refused\. The scene would be 4\.\d MB, and a scene file holds at most 4\.0 MB\.$/,
      );
      expect(s.getState().doc).toBe(before);
    });
  });
});
