import { useEffect, useRef, useState } from 'react';
import type { EditorView } from '@codemirror/view';
import type { Target } from '@sdfgraph/compiler';
import { useEditor, useSlice } from '../useEditor';
import { currentCode } from '../actions';
import { downloadText, fileNameFor } from '../store/fileIo';
import { createGlslView, setGlslText } from './glslView';

const TARGETS: { id: Target; label: string; ext: string }[] = [
  { id: 'snippet', label: 'Snippet (sdScene)', ext: '.snippet.glsl' },
  { id: 'webgl2', label: 'WebGL2 fragment', ext: '.webgl2.frag' },
  { id: 'webgl1', label: 'WebGL1 fragment', ext: '.webgl1.frag' },
  { id: 'shadertoy', label: 'Shadertoy', ext: '.shadertoy.glsl' },
];

/** The generated GLSL for a chosen target, highlighted, with Copy and Download. */
export function CodePanel() {
  const editor = useEditor();
  const { ui, docs } = editor;
  const target = useSlice(ui, (s) => s.codeTarget);
  const bake = useSlice(ui, (s) => s.codeBake);
  const doc = useSlice(docs, (s) => s.doc);
  const host = useRef<HTMLDivElement>(null);
  const view = useRef<EditorView | null>(null);
  const [ok, setOk] = useState(true);

  useEffect(() => {
    if (!host.current) return;
    view.current = createGlslView(host.current, '');
    return () => view.current?.destroy();
  }, []);

  useEffect(() => {
    // Compiling on every slider step would be wasted work; the text follows a moment later.
    const t = setTimeout(() => {
      const r = currentCode(editor, target, bake);
      setOk(r.ok);
      if (view.current) setGlslText(view.current, r.code);
    }, 120);
    return () => clearTimeout(t);
  }, [editor, doc, target, bake]);

  const copy = async () => {
    const r = currentCode(editor, target, bake);
    try {
      await navigator.clipboard.writeText(r.code);
      ui.getState().toast(`Copied the ${TARGETS.find((x) => x.id === target)?.label} GLSL.`);
    } catch {
      ui.getState().toast('The browser refused clipboard access; use Download GLSL instead.', 'error');
    }
  };
  const download = () => {
    const r = currentCode(editor, target, bake);
    downloadText(
      fileNameFor(docs.getState().doc.name, TARGETS.find((x) => x.id === target)!.ext),
      r.code,
      'text/plain',
    );
  };

  return (
    <div className="sg-code">
      <div className="sg-panel-bar">
        <label className="sg-inline">
          <span>Target</span>
          <select
            aria-label="Target"
            value={target}
            onChange={(e) => ui.getState().setCodeTarget(e.target.value as Target)}
          >
            {TARGETS.map((t) => (
              <option key={t.id} value={t.id}>
                {t.label}
              </option>
            ))}
          </select>
        </label>
        <label className="sg-inline">
          <input
            type="checkbox"
            checked={bake}
            onChange={(e) => ui.getState().setCodeBake(e.target.checked)}
            aria-label="Bake values"
          />
          <span>Bake values</span>
        </label>
        {!ok && <span className="sg-error-text">The graph does not compile; see Problems.</span>}
        <span className="sg-grow" />
        <button type="button" onClick={() => void copy()}>
          Copy GLSL
        </button>
        <button type="button" onClick={download}>
          Download GLSL
        </button>
      </div>
      <div className="sg-code-host" ref={host} data-testid="code-view" />
    </div>
  );
}
