import { defaultKeymap, history, historyKeymap, indentWithTab } from '@codemirror/commands';
import { cpp } from '@codemirror/lang-cpp';
import { bracketMatching, indentOnInput, syntaxHighlighting } from '@codemirror/language';
import { lintGutter, setDiagnostics, type Diagnostic } from '@codemirror/lint';
import { EditorState } from '@codemirror/state';
import { EditorView, highlightActiveLine, keymap, lineNumbers } from '@codemirror/view';
import type { CustomError } from '@sdfgraph/glsl';
import { highlight, theme } from '../shared/glslTheme';

/**
 * The custom GLSL node's code editor: CodeMirror 6 with the export panel's theme and colours (shared/glslTheme.ts),
 * editable, with the checker's problems as lint markers at their lines. CodeMirror keeps its own undo for
 * typing; the document's undo sees one step per committed change.
 */
export function createCodeEditor(parent: HTMLElement, text: string, onChange: (text: string) => void): EditorView {
  return new EditorView({
    parent,
    state: EditorState.create({
      doc: text,
      extensions: [
        lineNumbers(),
        lintGutter(),
        highlightActiveLine(),
        history(),
        indentOnInput(),
        bracketMatching(),
        keymap.of([indentWithTab, ...defaultKeymap, ...historyKeymap]),
        cpp(),
        syntaxHighlighting(highlight),
        theme,
        EditorView.contentAttributes.of({ 'aria-label': 'GLSL code of the node' }),
        EditorView.updateListener.of((u) => {
          if (u.docChanged) onChange(u.state.doc.toString());
        }),
      ],
    }),
  });
}

/** Replaces the editor's text when it differs (an undo or another tab changed the code). */
export function setCodeText(view: EditorView, text: string): void {
  if (view.state.doc.toString() === text) return;
  view.dispatch({ changes: { from: 0, to: view.state.doc.length, insert: text } });
}

/** Shows the checker's problems on their lines (1-based line and column, clamped to the text). */
export function showProblems(view: EditorView, errors: readonly CustomError[]): void {
  const doc = view.state.doc;
  const diagnostics: Diagnostic[] = errors.map((e) => {
    const line = doc.line(Math.min(Math.max(e.line, 1), doc.lines));
    const from = Math.min(line.from + Math.max(e.column - 1, 0), line.to);
    // The word (or the one character) at the problem's column, so the marker underlines what it names.
    const word = /^[A-Za-z0-9_.]+|^\S/.exec(doc.sliceString(from, line.to))?.[0].length ?? 0;
    return { from, to: from + word, severity: 'error', message: e.message };
  });
  view.dispatch(setDiagnostics(view.state, diagnostics));
}
