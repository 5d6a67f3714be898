import { cameraFromDocument } from '@sdfgraph/renderer';
import type { Diagnostic } from '@sdfgraph/graph';
import { showScene, type Editor } from '../editor';
import type { ViewportRenderer } from './rendererTypes';
import { viewOptions } from './renderOptions';

/**
 * Wires a renderer to the editor: hands it the current compiled scene, then keeps its options and
 * camera in step with the document, the viewer preferences and safe mode, turns shader errors into
 * problems on nodes, and reports drawn frames to the crash guard. Returns the function that undoes
 * all of it.
 */
export function attachRenderer(editor: Editor, renderer: ViewportRenderer): () => void {
  const { docs, ui, live, crashGuard } = editor;
  const applyOptions = () => {
    const { doc } = docs.getState();
    const next = viewOptions(doc, ui.getState().viewer, ui.getState().safeMode);
    if (JSON.stringify(next) === JSON.stringify(renderer.getOptions())) return;
    // New options can make a scene far heavier (steps, samples, resolution): guard their first frames.
    crashGuard.arm(doc);
    renderer.setOptions(next);
  };
  const doc = docs.getState().doc;
  applyOptions();
  renderer.setCamera(cameraFromDocument(doc));
  const result = live.state.getState().result;
  if (result) showScene(renderer, crashGuard, result, doc, editor.animator.frameOf(doc));
  editor.view.setState({ renderer, error: null });

  const offDoc = docs.subscribe((s, prev) => {
    if (s.doc.render !== prev.doc.render) applyOptions();
    if (s.doc.camera !== prev.doc.camera) renderer.setCamera(cameraFromDocument(s.doc));
  });
  const offUi = ui.subscribe((s, prev) => {
    if (s.viewer !== prev.viewer || s.safeMode !== prev.safeMode) applyOptions();
  });
  const offError = renderer.on('error', (report) => {
    if (report.kind !== 'driver') return;
    // Compiles finish after setScene returned: a rejected shader draws nothing new, the proven one stays.
    crashGuard.disarm();
    const problems: Diagnostic[] = report.problems.map((p) => ({
      severity: 'error',
      code: 'shader',
      path: p.sceneLine ? `shader line ${p.sceneLine}` : '(shader)',
      message: `Shader: ${p.message}`,
      ...(p.nodeId ? { nodeId: p.nodeId } : {}),
    }));
    live.setShaderErrors(problems);
  });
  const offCompile = renderer.on('compile', (c) => {
    if (!c.ok) return;
    live.setShaderErrors([]);
    // The new program draws from the next frame on: frames of the old one, drawn while it
    // compiled, must not count as proof that the new one works.
    crashGuard.arm(docs.getState().doc);
  });
  const offFrame = renderer.on('frame', () => crashGuard.frame());
  return () => {
    offDoc();
    offUi();
    offError();
    offCompile();
    offFrame();
    editor.view.setState({ renderer: null });
  };
}
