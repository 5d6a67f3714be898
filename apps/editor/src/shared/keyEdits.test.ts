import { describe, expect, it } from 'vitest';
import { isAnimatable, sampleTrack, type SceneDocument } from '@sdfgraph/graph';
import { CATALOG } from '@sdfgraph/compiler';
import { createEditor, type ViewHandles } from '../editor';
import { deleteKey, easeKey, keyAtPlayhead, keyCamera, moveKeyTo } from './keyEdits';

const scene = (): SceneDocument => ({
  format: 'sdfgraph',
  version: 2,
  nodes: [
    { id: 'ball', kind: 'sdf.sphere', params: { radius: 0.5 }, position: { x: 0, y: 0 } },
    { id: 'out', kind: 'scene.output', params: {}, position: { x: 200, y: 0 } },
  ],
  edges: [{ from: { node: 'ball', port: 'out' }, to: { node: 'out', port: 'shape' } }],
  output: 'out',
});

function editorWith(doc: SceneDocument) {
  const data = new Map<string, unknown>();
  const editor = createEditor({
    storage: { get: async (k) => data.get(k), set: async (k, v) => void data.set(k, v) },
    kv: null,
  });
  editor.docs.getState().replaceDocument(doc);
  return editor;
}

/** The part of the renderer the key edits and the animator call. */
const fakeRenderer = (view: object) =>
  ({
    getCamera: () => view,
    setCamera: () => {},
    setTime: () => {},
    updateParams: () => {},
    setScene: () => true,
    pause: () => {},
  }) as unknown as ViewHandles['renderer'];

const radius = { node: 'ball', param: 'radius' };

describe('timeline key edits', () => {
  it('keys at the playhead, eases, moves and deletes, each one undo step', () => {
    const editor = editorWith(scene());
    const keys = () => editor.docs.getState().doc.animation?.tracks[0]?.keys;
    expect(keyAtPlayhead(editor, radius, 0.5)).toBeNull();
    editor.playback.getState().seek(1.5, editor.docs.getState().doc.animation);
    expect(keyAtPlayhead(editor, radius, 2)).toBeNull();
    easeKey(editor, { track: 0, key: 0 }, 'smooth');
    moveKeyTo(editor, { track: 0, key: 1 }, 3);
    expect(keys()).toEqual([
      { t: 0, value: 0.5, ease: 'smooth' },
      { t: 3, value: 2 },
    ]);
    expect(editor.playback.getState().selected).toEqual({ track: 0, key: 1 });
    deleteKey(editor, { track: 0, key: 1 });
    expect(keys()).toEqual([{ t: 0, value: 0.5, ease: 'smooth' }]);
    expect(editor.playback.getState().selected).toBeNull();
    editor.docs.getState().undo();
    expect(keys()?.map((k) => k.t)).toEqual([0, 3]);
  });

  it('keys an int param (Menger iterations) as a rounding track, whose values stay whole between keys', () => {
    const doc = scene();
    doc.nodes[0] = { id: 'm', kind: 'fractal.menger', params: { iterations: 2, size: 1 }, position: { x: 0, y: 0 } };
    doc.edges[0].from.node = 'm';
    const editor = editorWith(doc);
    const spec = CATALOG.get('fractal.menger')!.params[0];
    // The inspector shows the key button on params isAnimatable accepts.
    expect([spec.type, isAnimatable(spec)]).toEqual(['int', true]);
    const iterations = { node: 'm', param: 'iterations' };
    expect(keyAtPlayhead(editor, iterations, 2, true)).toBeNull();
    editor.playback.getState().seek(4, editor.docs.getState().doc.animation);
    expect(keyAtPlayhead(editor, iterations, 6, true)).toBeNull();
    const track = editor.docs.getState().doc.animation!.tracks[0];
    expect(track).toEqual({
      target: iterations,
      keys: [
        { t: 0, value: 2 },
        { t: 4, value: 6 },
      ],
      round: true,
    });
    expect(sampleTrack(track, 1.4)).toBe(3);
    expect(keyAtPlayhead(editor, iterations, 2.5, true)).toBe(
      'Key 1 of param "iterations" of node "m" (Menger Sponge): the value must be a whole number.',
    );
  });

  it('refuses a value out of the param range with the validator message, changing nothing', () => {
    const editor = editorWith(scene());
    expect(keyAtPlayhead(editor, radius, 500)).toBe(
      'Key 0 of param "radius" of node "ball" (Sphere): the value must be between 0.001 and 100 (got 500).',
    );
    expect(editor.docs.getState().doc.animation).toBeUndefined();
  });

  it('Key camera stores the view as the scene camera when there is none, then keys eye, target and fov in one step', () => {
    const editor = editorWith(scene());
    const view = { eye: [1.23456, 2, 3], target: [0, 0.5, 0], up: [0, 1, 0], fov: 47.04 };
    editor.view.setState({ renderer: fakeRenderer(view), error: null });
    const before = editor.docs.temporal.getState().pastStates.length;
    keyCamera(editor);
    const doc = editor.docs.getState().doc;
    expect(doc.camera).toEqual({ eye: [1.235, 2, 3], target: [0, 0.5, 0] });
    expect(doc.animation?.tracks).toEqual([
      { target: { camera: 'eye' }, keys: [{ t: 0, value: [1.235, 2, 3] }] },
      { target: { camera: 'target' }, keys: [{ t: 0, value: [0, 0.5, 0] }] },
      { target: { camera: 'fov' }, keys: [{ t: 0, value: 47 }] },
    ]);
    expect(editor.docs.temporal.getState().pastStates.length).toBe(before + 1);
    editor.docs.getState().undo();
    expect(editor.docs.getState().doc.camera).toBeUndefined();
  });
});
