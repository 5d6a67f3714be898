import { useEffect, useMemo, useRef, useState } from 'react';
import type { EditorView } from '@codemirror/view';
import { checkCustomFunction, type CustomError } from '@sdfgraph/glsl';
import type { GlslDefinition } from '@sdfgraph/graph';
import { createCodeEditor, setCodeText, showProblems } from './codeEditor';

/** How long typing may pause before the code goes into the document (one undo step, one recompile). */
const COMMIT_DELAY_MS = 400;
/** How long typing may pause before the code is checked: the parser takes up to a second or so (syntax.ts). */
const CHECK_DELAY_MS = 150;

/** The signature the checker needs: colour params are vec3 to the body. */
function signatureOf(def: GlslDefinition) {
  return {
    params: def.params.map((p) => ({
      name: p.name,
      type: p.type === 'float' ? ('float' as const) : ('vec3' as const),
    })),
    shapes: def.shapes,
  };
}

/**
 * The code of a GLSL definition in a CodeMirror editor. Every keystroke is checked at once (markers at the
 * lines, the messages below); the text goes into the document after a pause in typing, bad or not, so a
 * half-written body is never lost, while the viewport keeps the last shader that compiled.
 */
export function GlslCodeField({ def, onCommit }: { def: GlslDefinition; onCommit(code: string): void }) {
  const host = useRef<HTMLDivElement>(null);
  const view = useRef<EditorView | null>(null);
  // The text last checked: updated after a pause in typing, so keystrokes never wait for the parser.
  const [text, setText] = useState(def.glsl.code);
  const checkTimer = useRef<number | null>(null);
  const pending = useRef<number | null>(null);
  const commit = useRef(onCommit);
  commit.current = onCommit;
  const signature = useMemo(() => signatureOf(def), [def]);
  const errors: CustomError[] = useMemo(() => {
    const r = checkCustomFunction(text, signature);
    return r.ok ? [] : r.errors;
  }, [text, signature]);

  useEffect(() => {
    const v = createCodeEditor(host.current!, def.glsl.code, (next) => {
      if (checkTimer.current !== null) window.clearTimeout(checkTimer.current);
      checkTimer.current = window.setTimeout(() => {
        checkTimer.current = null;
        setText(next);
      }, CHECK_DELAY_MS);
      if (pending.current !== null) window.clearTimeout(pending.current);
      pending.current = window.setTimeout(() => {
        pending.current = null;
        commit.current(next);
      }, COMMIT_DELAY_MS);
    });
    view.current = v;
    return () => {
      // Leaving the inspector while a change waits: it still goes into the document.
      if (checkTimer.current !== null) window.clearTimeout(checkTimer.current);
      if (pending.current !== null) {
        window.clearTimeout(pending.current);
        commit.current(v.state.doc.toString());
      }
      v.destroy();
      view.current = null;
    };
    // The editor is made once per definition; later code changes arrive through the effect below.
    // eslint-disable-next-line react-hooks/exhaustive-deps
  }, [def.id]);

  // An undo, or an edit elsewhere, changed the stored code: show it, unless a change of ours is waiting.
  useEffect(() => {
    if (view.current && pending.current === null) {
      setCodeText(view.current, def.glsl.code);
      setText(def.glsl.code);
    }
  }, [def.glsl.code]);

  useEffect(() => {
    if (view.current) showProblems(view.current, errors);
  }, [errors]);

  return (
    <div className="sg-glsl-field">
      <div ref={host} className="sg-glsl-editor" data-testid="glsl-code" />
      {errors.length === 0 ? (
        <p className="sg-muted" data-testid="glsl-status">
          The code is valid GLSL for a node.
        </p>
      ) : (
        <ul className="sg-glsl-errors" role="alert" data-testid="glsl-errors">
          {errors.map((e, i) => (
            <li key={i}>
              <span className="sg-glsl-line">line {e.line}</span> {e.message}
            </li>
          ))}
        </ul>
      )}
    </div>
  );
}
