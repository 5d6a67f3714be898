import { HighlightStyle } from '@codemirror/language';
import { EditorView } from '@codemirror/view';
import { tags as t } from '@lezer/highlight';

/** The dark theme of the app's GLSL views (the export panel and the custom node's code editor). */
export const theme = EditorView.theme(
  {
    '&': { backgroundColor: '#15171b', color: '#c9d1d9', height: '100%', fontSize: '12px' },
    '.cm-scroller': { fontFamily: 'ui-monospace, SFMono-Regular, Menlo, Consolas, monospace', lineHeight: '1.45' },
    '.cm-gutters': { backgroundColor: '#15171b', color: '#4b5563', border: 'none' },
    '.cm-activeLine': { backgroundColor: '#1d2026' },
    '.cm-activeLineGutter': { backgroundColor: '#1d2026' },
    '&.cm-focused': { outline: '1px solid #4a7dd8' },
    '.cm-selectionBackground, &.cm-focused .cm-selectionBackground': { backgroundColor: '#2b4a7a !important' },
    '.cm-cursor': { borderLeftColor: '#c9d1d9' },
  },
  { dark: true },
);

/** GLSL token colours, shared with the custom node's code editor. */
export const highlight = HighlightStyle.define([
  { tag: [t.keyword, t.controlKeyword, t.modifier], color: '#ff7b72' },
  { tag: [t.typeName, t.standard(t.typeName)], color: '#79c0ff' },
  { tag: [t.number, t.bool], color: '#f2cc60' },
  { tag: [t.function(t.variableName), t.function(t.propertyName)], color: '#d2a8ff' },
  { tag: [t.comment, t.lineComment, t.blockComment], color: '#6e7681', fontStyle: 'italic' },
  { tag: [t.processingInstruction, t.meta], color: '#8b949e' },
  { tag: [t.operator, t.punctuation], color: '#a5b0bd' },
  { tag: t.string, color: '#a5d6ff' },
  { tag: t.variableName, color: '#c9d1d9' },
]);
