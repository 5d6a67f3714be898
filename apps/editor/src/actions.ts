import { CATALOG, compileGraph, type Target } from '@sdfgraph/compiler';
import { formatDiagnostics, LIMITS, parseDocument, type SceneDocument } from '@sdfgraph/graph';
import type { Editor } from './editor';
import { emptyScene } from './defaultScene';
import { autoLayout } from './canvas/autoLayout';
import { estimatedNodeSize, placeNewNode } from './canvas/placement';
import { extractFragment, parseFragment } from './store/fragment';
import { encodeShareHash } from './store/share';
import { downloadText, fileNameFor } from './store/fileIo';
import type { Group } from './store/library';
import type { Draft } from './store/drafts';
import { parseSaved, serializeForSave, textBytes } from './store/savedText';
import { openOver } from './keepWork';
import { featuresOf } from '@sdfgraph/renderer';
import { effectiveOptions } from './viewport/renderOptions';
import { insertWithDefinitions, withDefinitions } from './definitionActions';
import { currentCatalog } from './shared/useScope';

/**
 * Editor actions shared by the toolbar, the keyboard shortcuts and the menus. Each takes the editor
 * and does one user-visible thing, reporting refusals through a toast.
 */

/** Text that the last in-app copy produced, for pasting when the system clipboard is unavailable. */
let localClipboard = '';

export function copySelection(e: Editor): string | null {
  const { graph: doc, selection } = e.docs.getState();
  const frag = extractFragment(doc, selection);
  if (frag.nodes.length === 0) return null;
  localClipboard = JSON.stringify(withDefinitions(e.docs.getState().doc, frag));
  return localClipboard;
}

export function cutSelection(e: Editor): string | null {
  const text = copySelection(e);
  if (text) deleteSelection(e);
  return text;
}

/**
 * Deletes the selected nodes and edges (Delete key, the canvas toolbar, cut). The scene's output node
 * stays, since a scene always has exactly one; when it was selected a toast names it and says why, so
 * Delete never does nothing silently (issue 19, item 4).
 */
export function deleteSelection(e: Editor): void {
  const { graph: doc, selection, selectedEdges } = e.docs.getState();
  const output = doc.nodes.find((n) => n.id === doc.output);
  const others = selection.filter((id) => id !== doc.output).length + selectedEdges.length;
  e.docs.getState().deleteSelection();
  if (!output || !selection.includes(output.id)) return;
  const name = output.label || (currentCatalog(e).get(output.kind)?.title ?? 'Scene Output');
  const why = `${name} stays: every scene has one output, and it draws whatever is connected to it.`;
  e.ui
    .getState()
    .toast(
      others > 0
        ? `${why} The rest of the selection was deleted.`
        : `${why} To clear the scene, delete the nodes connected to it.`,
    );
}

/** Pastes clipboard text (a fragment or a whole scene) next to where it was copied from. */
export function pasteText(e: Editor, text: string | null): void {
  const source = text ?? localClipboard;
  if (source.length > LIMITS.fileBytes || textBytes(source) > LIMITS.fileBytes) {
    e.ui
      .getState()
      .toast(
        `The paste was refused: the clipboard holds ${(textBytes(source) / 1024 / 1024).toFixed(1)} MB, and a ` +
          `scene holds at most ${LIMITS.fileBytes / 1024 / 1024} MB.`,
        'error',
      );
    return;
  }
  const frag = parseFragment(source);
  if (!frag) {
    e.ui.getState().toast('The clipboard holds no sdfgraph nodes.', 'error');
    return;
  }
  const r = insertWithDefinitions(e, frag, { x: 40, y: 40 });
  if (typeof r === 'string') e.ui.getState().toast(r, 'error');
}

export function duplicateSelection(e: Editor): void {
  const { graph: doc, selection } = e.docs.getState();
  const frag = extractFragment(doc, selection);
  if (frag.nodes.length === 0) return;
  const r = e.docs.getState().insertFragment(frag, { x: 40, y: 40 });
  if (typeof r === 'string') e.ui.getState().toast(r, 'error');
}

/**
 * Adds a node of `kind` where the user can see it (palette click, Enter on a palette entry): beside
 * the selected node, or in the free spot nearest the centre of the visible canvas; when the visible
 * canvas is full, the view zooms out to show it with the rest.
 */
export function addNodeAtCenter(e: Editor, kind: string): void {
  const { graph: doc, selection } = e.docs.getState();
  const size = estimatedNodeSize(kind);
  // Nodes not measured yet (the one clicked in just before) count at their estimated size.
  const measured = e.canvasActions.sizes();
  const sizes = new Map(doc.nodes.map((n) => [n.id, measured.get(n.id) ?? estimatedNodeSize(n.kind)]));
  const at = placeNewNode(doc, e.canvasActions.view(), sizes, selection, size);
  const r = e.docs.getState().addNode(kind, { x: Math.round(at.x), y: Math.round(at.y) });
  if ('reason' in r) e.ui.getState().toast(r.reason, 'error');
  else if (!at.inView) e.canvasActions.reveal({ ...at, ...size });
}

export function layoutGraph(e: Editor): void {
  const pos = autoLayout(e.docs.getState().graph, e.canvasActions.sizes());
  e.docs.getState().moveNodes(pos);
  requestAnimationFrame(() => e.canvasActions.frameAll());
}

export function newScene(e: Editor): void {
  const { keptDraft } = openOver(e, emptyScene());
  e.ui
    .getState()
    .toast(
      keptDraft
        ? 'New empty scene. The previous one is kept under Drafts, and Undo brings it back.'
        : 'New empty scene. Undo brings the previous one back.',
    );
  requestAnimationFrame(() => e.canvasActions.frameAll());
}

/** Opens a document (from a file, a preset or a link) as one undoable step; the work it replaces is kept as a draft. */
export function openDocument(e: Editor, doc: SceneDocument, source: string): void {
  const { keptDraft } = openOver(e, structuredClone(doc));
  e.ui
    .getState()
    .toast(
      keptDraft
        ? `Opened ${source}. The previous scene is kept under Drafts, and Undo returns to it.`
        : `Opened ${source}. Undo returns to the previous scene.`,
    );
  requestAnimationFrame(() => e.canvasActions.frameAll());
}

/** Reads an imported file; an invalid one lists every problem and leaves the scene untouched. */
export function importText(e: Editor, text: string | Uint8Array, fileName: string): boolean {
  const r = parseDocument(text, CATALOG);
  if (!r.ok) {
    e.ui.getState().showImportErrors(fileName, formatDiagnostics(r.errors).split('\n'));
    return false;
  }
  openDocument(e, r.value, `"${fileName}"`);
  return true;
}

export async function importFile(e: Editor, file: File): Promise<void> {
  if (file.size > 4 * 1024 * 1024) {
    e.ui.getState().showImportErrors(file.name, [`error: (file): The file is larger than 4 MB.`]);
    return;
  }
  importText(e, new Uint8Array(await file.arrayBuffer()), file.name);
}

export function saveToFile(e: Editor): void {
  const doc = e.docs.getState().doc;
  downloadText(fileNameFor(doc.name, '.sdfgraph.json'), serializeForSave(doc), 'application/json');
}

/** Offers a draft's text as a file, exactly as it was kept (a draft that does not open can be fixed by hand). */
export function downloadDraft(d: Pick<Draft, 'name' | 'text'>): void {
  downloadText(fileNameFor(d.name, '.sdfgraph.json'), d.text, 'application/json');
}

export function shareUrl(e: Editor): string {
  const url = new URL(window.location.href);
  url.hash = encodeShareHash(e.docs.getState().doc);
  return url.toString();
}

/**
 * The code of the current graph for a target, compiled fresh so it matches the document exactly.
 * Full shaders use the scene's code-changing render options (bounces, supersampling, step cap).
 */
export function currentCode(e: Editor, target: Target, bake: boolean): { ok: boolean; code: string } {
  const doc = e.docs.getState().doc;
  const r = compileGraph(doc, { target, bake, features: featuresOf(effectiveOptions(doc, {})) });
  return {
    ok: r.ok,
    code: r.ok ? r.code : `// The graph does not compile:\n${r.diagnostics.map((d) => `// ${d.message}`).join('\n')}\n`,
  };
}

/** Inserts a copy of a saved group centred on `at` (default: the centre of the canvas view). */
export function insertGroup(e: Editor, group: Group, at = e.canvasActions.center()): void {
  const xs = group.fragment.nodes.map((n) => n.position.x);
  const ys = group.fragment.nodes.map((n) => n.position.y);
  const offset = {
    x: Math.round(at.x - (Math.min(...xs) + Math.max(...xs)) / 2),
    y: Math.round(at.y - (Math.min(...ys) + Math.max(...ys)) / 2),
  };
  const r = e.docs.getState().insertFragment(group.fragment, offset);
  if (typeof r === 'string') e.ui.getState().toast(r, 'error');
  else e.library.recordInstance(group, r);
}

/** Conflict notice: open the version another tab saved (this tab's stays a draft; undoable). */
export async function openOtherTabVersion(e: Editor): Promise<void> {
  const doc = await e.autosave.takeTheirs();
  if (!doc) {
    e.ui
      .getState()
      .toast("The other tab's version could not be read; this tab's version is still kept as a draft.", 'error');
    return;
  }
  e.docs.getState().replaceDocument(doc);
  e.ui
    .getState()
    .toast(
      "Opened the version saved in the other tab. This tab's version is kept under Drafts; Undo also brings it back.",
    );
}

/** Conflict notice: this tab's version becomes the autosaved one (the other tab's is kept as a draft). */
export async function keepThisTabVersion(e: Editor): Promise<void> {
  await e.autosave.keepMine();
  if (e.autosave.state.getState().status !== 'error')
    e.ui.getState().toast("This tab's version is autosaved again. The other tab's version is kept under Drafts.");
}

/** Opens a recovered draft as one undoable step (the draft stays in the list). */
export function openDraft(e: Editor, draft: Draft): void {
  const r = parseSaved(draft.text, CATALOG);
  if (!r.ok) {
    e.ui.getState().showImportErrors('The draft', formatDiagnostics(r.errors).split('\n'));
    return;
  }
  e.ui.getState().openDialog(null);
  openDocument(e, r.value, 'the draft');
}
