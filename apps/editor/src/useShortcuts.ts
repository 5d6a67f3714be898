import { useEffect } from 'react';
import type { Editor } from './editor';
import {
  copySelection,
  cutSelection,
  deleteSelection,
  duplicateSelection,
  layoutGraph,
  pasteText,
  saveToFile,
} from './actions';

/** True when keys typed now belong to a text field (or CodeMirror), not to the graph. */
function typingInField(target: EventTarget | null): boolean {
  const el = target as HTMLElement | null;
  if (!el || !el.closest) return false;
  if (el.closest('.cm-editor')) return true;
  if (el.isContentEditable) return true;
  const tag = el.tagName;
  if (tag === 'TEXTAREA' || tag === 'SELECT') return true;
  if (tag === 'INPUT')
    return !['checkbox', 'radio', 'button', 'range', 'color'].includes((el as HTMLInputElement).type);
  return false;
}

/**
 * The editor's keyboard shortcuts and clipboard handling. Copy and paste use the clipboard events,
 * so nodes travel between tabs as JSON without asking for clipboard permission.
 */
export function useShortcuts(editor: Editor, openFile: () => void): void {
  useEffect(() => {
    const { docs, ui } = editor;
    const onKey = (e: KeyboardEvent) => {
      if (document.querySelector('dialog[open]')) return;
      const mod = e.ctrlKey || e.metaKey;
      const key = e.key.toLowerCase();
      const field = typingInField(e.target);
      if (mod && key === 'z' && !field) {
        e.preventDefault();
        if (e.shiftKey) docs.getState().redo();
        else docs.getState().undo();
      } else if (mod && key === 'y' && !field) {
        e.preventDefault();
        docs.getState().redo();
      } else if (mod && key === 's') {
        e.preventDefault();
        saveToFile(editor);
      } else if (mod && key === 'o') {
        e.preventDefault();
        openFile();
      } else if (field) {
        return;
      } else if (mod && key === 'd') {
        e.preventDefault();
        duplicateSelection(editor);
      } else if (mod && key === 'a') {
        e.preventDefault();
        docs.getState().selectAll();
      } else if (mod && key === 'g') {
        e.preventDefault();
        ui.getState().openDialog('group');
      } else if (mod || e.altKey) {
        return;
      } else if (key === 'delete' || key === 'backspace') {
        e.preventDefault();
        deleteSelection(editor);
      } else if (key === 'f') {
        editor.canvasActions.frameAll();
      } else if (key === 'l') {
        layoutGraph(editor);
      } else if (key === '/') {
        e.preventDefault();
        document.getElementById('sg-palette-search')?.focus();
      } else if (key === '?') {
        ui.getState().openDialog('help');
      } else if (key === 'escape') {
        // Inside an open definition, Escape goes up one level (the breadcrumbs' parent).
        const depth = docs.getState().path.length;
        if (depth > 0) docs.getState().closeDefinition(depth - 1);
        else docs.getState().select([]);
      }
    };
    const onCopy = (e: ClipboardEvent) => {
      if (typingInField(e.target) || window.getSelection()?.toString()) return;
      const text = e.type === 'cut' ? cutSelection(editor) : copySelection(editor);
      if (!text) return;
      e.preventDefault();
      e.clipboardData?.setData('text/plain', text);
    };
    const onPaste = (e: ClipboardEvent) => {
      if (typingInField(e.target) || document.querySelector('dialog[open]')) return;
      e.preventDefault();
      pasteText(editor, e.clipboardData?.getData('text/plain') || null);
    };
    window.addEventListener('keydown', onKey);
    document.addEventListener('copy', onCopy);
    document.addEventListener('cut', onCopy);
    document.addEventListener('paste', onPaste);
    return () => {
      window.removeEventListener('keydown', onKey);
      document.removeEventListener('copy', onCopy);
      document.removeEventListener('cut', onCopy);
      document.removeEventListener('paste', onPaste);
    };
  }, [editor, openFile]);
}
