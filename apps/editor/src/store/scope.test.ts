import { describe, expect, it } from 'vitest';
import { CATALOG } from '@sdfgraph/compiler';
import type { GraphDefinition } from '@sdfgraph/graph';
import { createDocumentStore } from './documentStore';
import { emptyScene } from '../defaultScene';
import { blobScene } from './testScenes';
import { problemsIn, prunePath, scopeTitles, selectProblemNode, viewOf, writeBack } from './scope';

describe('scope', () => {
  it('shows a definition graph as a document and writes an edited one back', () => {
    const doc = blobScene();
    expect(viewOf(doc, [])).toBe(doc);
    const view = viewOf(doc, ['blob']);
    expect(view.nodes.map((n) => n.id)).toEqual(['size', 'sphere1', 'defOut']);
    expect(view.output).toBe('defOut');
    const edited = { ...view, nodes: view.nodes.filter((n) => n.id !== 'sphere1') };
    const back = writeBack(doc, ['blob'], edited);
    expect((back.definitions![0] as GraphDefinition).graph.nodes.map((n) => n.id)).toEqual(['size', 'defOut']);
    expect(back.nodes).toBe(doc.nodes);
    expect(prunePath(doc, ['blob', 'gone'])).toEqual(['blob']);
    expect(scopeTitles(doc, ['blob'])).toEqual(['Scene', 'Blob']);
  });

  it('keeps the problems of the graph shown: a definition may hold ids the scene has too', () => {
    const doc = blobScene();
    const problems = [
      { path: 'nodes[1].params.size', nodeId: 'blob1', message: 'scene' },
      { path: 'definitions[0].graph.nodes[1].params.radius', nodeId: 'sphere1', message: 'inside' },
      { path: 'render.maxSteps', message: 'no node' },
    ];
    expect(problemsIn(problems, doc, []).map((p) => p.message)).toEqual(['scene', 'no node']);
    expect(problemsIn(problems, doc, ['blob']).map((p) => p.message)).toEqual(['inside', 'no node']);
  });

  it('edits inside an open definition with the ordinary actions, undo and all', () => {
    const s = createDocumentStore(blobScene(), CATALOG);
    s.getState().select(['blob1']);
    s.getState().openDefinition('blob');
    expect(s.getState().path).toEqual(['blob']);
    expect(s.getState().selection).toEqual([]);
    expect(s.getState().graph.nodes.map((n) => n.id)).toEqual(['size', 'sphere1', 'defOut']);

    const r = s.getState().addNode('sdf.box', { x: 0, y: 200 });
    expect(r).toEqual({ id: 'box1' });
    const def = () => s.getState().doc.definitions![0] as GraphDefinition;
    expect(def().graph.nodes.map((n) => n.id)).toContain('box1');
    // The scene's own nodes are untouched.
    expect(s.getState().doc.nodes.map((n) => n.id)).toEqual(['output', 'blob1', 'blob2', 'union1']);
    expect(s.getState().setParam('box1', 'size', [0.2, 0.2, 0.2])).toBeNull();
    expect(def().graph.nodes.find((n) => n.id === 'box1')!.params.size).toEqual([0.2, 0.2, 0.2]);
    // A refused edit inside names the problem and changes nothing.
    expect(s.getState().setParam('box1', 'size', [-3, 0, 0])).toMatch(/size/);

    s.getState().undo();
    expect(def().graph.nodes.find((n) => n.id === 'box1')!.params.size).toEqual([0.5, 0.5, 0.5]);
    s.getState().undo();
    expect(s.getState().graph.nodes.map((n) => n.id)).toEqual(['size', 'sphere1', 'defOut']);
    s.getState().closeDefinition(0);
    expect(s.getState().graph).toBe(s.getState().doc);
  });

  it('opens the definition a problem is inside to select its node, and goes back for a scene problem', () => {
    const s = createDocumentStore(blobScene(), CATALOG);
    selectProblemNode(s, 'definitions[0].graph.nodes[1].params.radius', 'sphere1');
    expect(s.getState().path).toEqual(['blob']);
    expect(s.getState().selection).toEqual(['sphere1']);
    selectProblemNode(s, 'nodes[1].params.size', 'blob1');
    expect(s.getState().path).toEqual([]);
    expect(s.getState().selection).toEqual(['blob1']);
  });

  it('closes a definition that undo takes away', () => {
    const s = createDocumentStore(emptyScene(), CATALOG);
    s.getState().replaceDocument(blobScene());
    s.getState().openDefinition('blob');
    s.getState().undo();
    expect(s.getState().path).toEqual([]);
    expect(s.getState().graph).toBe(s.getState().doc);
  });
});
