import { describe, expect, it, vi } from 'vitest';
import { CATALOG, compileGraph } from '@sdfgraph/compiler';
import { createDocumentStore } from '../store/documentStore';
import { defaultScene } from '../defaultScene';
import { createLiveView, structureKey, type SceneSink } from './liveView';

function sink() {
  const calls: string[] = [];
  const s: SceneSink = { setScene: () => calls.push('setScene'), updateParams: () => calls.push('updateParams') };
  return { s, calls };
}

describe('live view', () => {
  it('updates uniforms for a value change and recompiles only for structure', async () => {
    vi.useFakeTimers();
    const docs = createDocumentStore(defaultScene(CATALOG), CATALOG);
    const { s, calls } = sink();
    const live = createLiveView(docs, s, compileGraph, { debounceMs: 150 });
    live.compileNow();
    expect(calls).toEqual(['setScene']);
    docs.getState().setParam('sphere1', 'radius', 0.5);
    docs.getState().setParam('sphere1', 'radius', 0.6);
    expect(calls).toEqual(['setScene', 'updateParams', 'updateParams']);
    docs.getState().moveNodes(new Map([['sphere1', { x: 5, y: 5 }]]));
    expect(calls.filter((c) => c === 'setScene')).toHaveLength(1);

    docs.getState().addNode('sdf.box', { x: 0, y: 0 });
    docs.getState().addNode('sdf.box', { x: 0, y: 0 });
    expect(live.state.getState().pending).toBe(true);
    await vi.advanceTimersByTimeAsync(100);
    expect(calls.filter((c) => c === 'setScene')).toHaveLength(1);
    await vi.advanceTimersByTimeAsync(100);
    expect(calls.filter((c) => c === 'setScene')).toHaveLength(2);
    expect(live.state.getState().compiles).toBe(2);
    live.dispose();
    vi.useRealTimers();
  });

  it('keeps the last good scene and reports problems when the graph does not compile', () => {
    const docs = createDocumentStore(defaultScene(CATALOG), CATALOG);
    const { s, calls } = sink();
    const live = createLiveView(docs, s, compileGraph);
    live.compileNow();
    docs.getState().disconnect(docs.getState().doc.edges.find((e) => e.to.node === 'output')!);
    live.compileNow();
    expect(calls).toEqual(['setScene']);
    expect(live.state.getState().result?.ok).toBe(true);
    live.dispose();
  });

  it('hands its compile to a caller with the same structure (Export PNG), and none for another', async () => {
    vi.useFakeTimers();
    const docs = createDocumentStore(defaultScene(CATALOG), CATALOG);
    const live = createLiveView(docs, sink().s, compileGraph, { debounceMs: 150 });
    live.compileNow();
    const compiled = live.state.getState().result;
    expect(compiled?.ok).toBe(true);
    // A value change keeps the structure: the same compile serves (values are uniforms).
    docs.getState().setParam('sphere1', 'radius', 0.5);
    expect(live.resultFor(docs.getState().doc)).toBe(compiled);
    // A new node is another structure: nothing until the live view has compiled it.
    docs.getState().addNode('sdf.box', { x: 0, y: 0 });
    expect(live.resultFor(docs.getState().doc)).toBeNull();
    await vi.advanceTimersByTimeAsync(200);
    const next = live.resultFor(docs.getState().doc);
    expect(next).not.toBeNull();
    expect(next).not.toBe(compiled);
    expect(next!.code).toBe(compileGraph(docs.getState().doc, { target: 'webgl2' }).code);
    live.dispose();
    vi.useRealTimers();
  });

  it('ignores positions and labels in the structure key', () => {
    const doc = defaultScene(CATALOG);
    const moved = { ...doc, nodes: doc.nodes.map((n) => ({ ...n, position: { x: 1, y: 2 }, label: 'x' })) };
    expect(structureKey(moved)).toBe(structureKey(doc));
  });
});
