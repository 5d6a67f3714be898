import { createStore, type StoreApi } from 'zustand/vanilla';
import type { CompileOptions, CompileResult } from '@sdfgraph/compiler';
import type { Diagnostic, SceneDocument } from '@sdfgraph/graph';
import type { DocumentStore } from '../store/documentStore';
import { edgeKey } from '../store/edgeKey';

/** The part of the renderer the live view drives. */
export interface SceneSink {
  /** Swaps in a newly compiled scene (the renderer keeps showing the old one until it is ready). */
  setScene(result: CompileResult, doc: SceneDocument): void;
  /** Uploads new param values for the current scene; never recompiles. */
  updateParams(doc: SceneDocument): void;
}

export interface LiveState {
  /** Problems from the last compile of the graph. */
  diagnostics: Diagnostic[];
  /** Problems the GPU driver reported for the last shader, mapped to nodes where possible. */
  shaderErrors: Diagnostic[];
  /** True while a structure change waits for its debounced compile. */
  pending: boolean;
  /** How many times the graph was compiled and handed to the renderer. */
  compiles: number;
  /** The last successful compile. */
  result: CompileResult | null;
}

export interface LiveView {
  state: StoreApi<LiveState>;
  /** Compiles now, skipping the debounce (used on load and by tests). */
  compileNow(): void;
  /**
   * The last good compile when it is `doc`'s (the same structure; values are uniforms), else null:
   * Export PNG then takes it instead of compiling the graph again on the page's thread.
   */
  resultFor(doc: SceneDocument): CompileResult | null;
  /** Records shader compile problems from the renderer (an empty list clears them). */
  setShaderErrors(errors: Diagnostic[]): void;
  dispose(): void;
}

/** What decides whether a document change needs a new shader: kinds, wiring and the output. */
export function structureKey(doc: SceneDocument): string {
  return JSON.stringify([
    doc.output,
    doc.nodes.map((n) => `${n.id}:${n.kind}`),
    doc.edges.map(edgeKey),
    // A definition's head, graph structure and code are structure too; values inside it are uniforms.
    (doc.definitions ?? []).map((d) => [
      d.id,
      d.params.map((p) => `${p.name}:${p.type}`),
      d.shapes,
      d.graph && [d.graph.output, d.graph.nodes.map((n) => `${n.id}:${n.kind}`), d.graph.edges.map(edgeKey)],
      d.glsl ?? null,
    ]),
  ]);
}

/**
 * Keeps a renderer in step with the document store: a structure change recompiles after
 * `debounceMs`; a value change only re-uploads uniforms (renderer.updateParams), never recompiling.
 */
export function createLiveView(
  docs: DocumentStore,
  sink: SceneSink,
  compile: (doc: SceneDocument, options: CompileOptions) => CompileResult,
  options: { debounceMs?: number } = {},
): LiveView {
  const debounceMs = options.debounceMs ?? 150;
  const state = createStore<LiveState>()(() => ({
    diagnostics: [],
    shaderErrors: [],
    pending: false,
    compiles: 0,
    result: null,
  }));
  let compiledKey: string | null = null;
  let lastOk = false;
  let timer: ReturnType<typeof setTimeout> | null = null;

  const compileNow = () => {
    if (timer) clearTimeout(timer);
    timer = null;
    const doc = docs.getState().doc;
    const result = compile(doc, { target: 'webgl2' });
    compiledKey = structureKey(doc);
    lastOk = result.ok;
    const errors = result.diagnostics;
    if (result.ok) {
      sink.setScene(result, doc);
      state.setState({ diagnostics: errors, pending: false, compiles: state.getState().compiles + 1, result });
    } else {
      // The last good shader stays on screen; the problems go to the nodes and the problems panel.
      state.setState({ diagnostics: errors, pending: false });
    }
  };

  const unsubscribe = docs.subscribe((s, prev) => {
    if (s.doc === prev.doc) return;
    const key = structureKey(s.doc);
    if (key === compiledKey && lastOk) {
      if (timer) {
        // The structure went back to what is compiled (an undo within the debounce): no compile needed.
        clearTimeout(timer);
        timer = null;
        state.setState({ pending: false });
      }
      sink.updateParams(s.doc);
      return;
    }
    if (timer) clearTimeout(timer);
    state.setState({ pending: true });
    timer = setTimeout(compileNow, debounceMs);
  });

  return {
    state,
    compileNow,
    resultFor: (doc) => (lastOk && compiledKey === structureKey(doc) ? state.getState().result : null),
    setShaderErrors: (shaderErrors) => state.setState({ shaderErrors }),
    dispose() {
      if (timer) clearTimeout(timer);
      unsubscribe();
    },
  };
}
