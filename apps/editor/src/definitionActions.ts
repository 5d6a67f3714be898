import {
  definitionIdOf,
  definitionKind,
  extractDefinition,
  inlineInstance,
  removeDefinition,
  type Definition,
  type SceneDocument,
} from '@sdfgraph/graph';
import { CATALOG } from '@sdfgraph/compiler';
import type { Editor } from './editor';
import { addNodeAtCenter } from './actions';
import { viewOf, writeBack } from './store/scope';
import { definitionUses } from './store/definitionEdits';
import {
  bundleOf,
  definitionFileText,
  freshDefinitionId,
  loadDefinitions,
  mergeBundle,
  parseDefinitionFile,
  type DefinitionBundle,
} from './store/definitionFiles';
import { downloadText, fileNameFor } from './store/fileIo';
import type { Fragment } from './store/fragment';

/**
 * Editor actions on definitions (issue 16): make one from the selection, add an instance, inline one,
 * delete, export to and import from a file, keep in the personal library. Each reports refusals through
 * a toast and leaves the document as it was.
 */

/** A param the Make definition dialog offers to expose: a param of a selected node, with its new name. */
export interface ExposedChoice {
  node: string;
  param: string;
  name: string;
}

/**
 * Runs `op` on the open graph seen as a document (the scene, or the open definition's graph with the
 * scene's definitions) and writes the result back: its nodes into the open graph, its definitions into the scene.
 */
function editOpenGraph(e: Editor, op: (view: SceneDocument) => SceneDocument): SceneDocument {
  const { doc, path } = e.docs.getState();
  const view = op(viewOf(doc, path));
  return writeBack({ ...doc, definitions: view.definitions }, path, view);
}

/** Replaces the selected nodes by one instance of a new definition "name"; returns null or why not. */
export function makeDefinition(e: Editor, name: string, exposed: ExposedChoice[]): string | null {
  const { doc, graph, path } = e.docs.getState();
  // Select all takes the output too; it stays where it is.
  const selection = e.docs.getState().selection.filter((id) => id !== graph.output);
  const title = name.trim().slice(0, 200) || 'My node';
  const id = freshDefinitionId(
    title,
    (doc.definitions ?? []).map((d) => d.id),
  );
  let instanceId = '';
  let refusal: string | null = null;
  const next = editOpenGraph(e, (view) => {
    const r = extractDefinition(view, selection, { id, name: title, exposed }, CATALOG);
    if (!r.ok) {
      refusal = r.reason;
      return view;
    }
    instanceId = r.instanceId;
    return r.doc;
  });
  if (refusal) return refusal;
  const reason = e.docs.getState().applyDocument(next, path.length ? [] : [instanceId]);
  if (reason) return reason;
  e.docs.getState().select([instanceId]);
  return null;
}

/** Adds an instance of definition `id` of the scene where the user can see it (palette click). */
export function addInstance(e: Editor, id: string): void {
  addNodeAtCenter(e, definitionKind(id));
}

/** Adds `bundle`'s definitions to the scene (reusing identical ones), then an instance of its main one. */
export function addBundleInstance(e: Editor, bundle: DefinitionBundle, at?: { x: number; y: number }): void {
  const merged = mergeBundle(e.docs.getState().doc, bundle);
  const reason = e.docs.getState().applyDocument(merged.doc);
  if (reason) return void e.ui.getState().toast(reason, 'error');
  if (!at) return addInstance(e, merged.main);
  const r = e.docs
    .getState()
    .addNode(definitionKind(merged.main), { x: Math.round(at.x - 70), y: Math.round(at.y - 20) });
  if ('reason' in r) e.ui.getState().toast(r.reason, 'error');
}

/** Replaces instance `nodeId` of the open graph by the nodes of its definition. */
export function inlineSelectedInstance(e: Editor, nodeId: string): void {
  let refusal: string | null = null;
  const next = editOpenGraph(e, (view) => {
    const r = inlineInstance(view, nodeId);
    if (!r.ok) {
      refusal = r.reason;
      return view;
    }
    return r.doc;
  });
  const reason = refusal ?? e.docs.getState().applyDocument(next);
  if (reason) e.ui.getState().toast(reason, 'error');
}

/** Deletes definition `id` from the scene; refused, naming the users, while an instance uses it. */
export function deleteDefinition(e: Editor, id: string): void {
  const doc = e.docs.getState().doc;
  const def = doc.definitions?.find((d) => d.id === id);
  if (!def) return;
  const uses = definitionUses(doc, id);
  const where = [
    ...(uses.scene.length
      ? [`${uses.scene.length} instance${uses.scene.length === 1 ? '' : 's'} in the scene (${uses.scene.join(', ')})`]
      : []),
    ...uses.definitions.map((d) => `definition "${d}"`),
  ];
  if (where.length)
    return void e.ui
      .getState()
      .toast(`“${def.name}” is still used by ${where.join(' and ')}: delete or inline those first.`, 'error');
  const r = removeDefinition(doc, id);
  const reason = r.ok ? e.docs.getState().applyDocument(r.doc) : r.reason;
  if (reason) e.ui.getState().toast(reason, 'error');
  else e.ui.getState().toast(`Deleted the definition “${def.name}”. Undo brings it back.`);
}

/** `frag` with the definitions of `doc` that its instances use, so that it pastes into another scene too. */
export function withDefinitions(doc: SceneDocument, frag: Fragment): Fragment {
  const byId = new Map<string, Definition>();
  for (const n of frag.nodes) {
    const id = definitionIdOf(n.kind);
    for (const d of (id && bundleOf(doc, id)?.definitions) || []) byId.set(d.id, d);
  }
  return byId.size ? { ...frag, definitions: [...byId.values()] } : frag;
}

/**
 * Pastes `frag` into the open graph, first adding the definitions it carries that the scene lacks
 * (a clash of ids renames the incoming one, and the pasted instances with it); one undo step.
 */
export function insertWithDefinitions(
  e: Editor,
  frag: Fragment,
  offset: { x: number; y: number },
): Map<string, string> | string {
  const docs = e.docs.getState();
  if (!frag.definitions?.length) return docs.insertFragment(frag, offset);
  const checked = loadDefinitions(frag.definitions);
  if (!checked.ok) return `The paste was refused: the definitions it carries have problems. ${checked.message}`;
  const last = checked.definitions[checked.definitions.length - 1];
  const merged = mergeBundle(docs.doc, { main: last.id, definitions: checked.definitions });
  const rekind = (kind: string) => {
    const id = definitionIdOf(kind);
    const to = id ? merged.renamed.get(id) : undefined;
    return to ? definitionKind(to) : kind;
  };
  const nodes = frag.nodes.map((n) => ({ ...n, kind: rekind(n.kind) }));
  docs.beginGesture();
  try {
    const reason = docs.applyDocument(merged.doc);
    const r = reason ?? e.docs.getState().insertFragment({ ...frag, nodes }, offset);
    // A refused paste leaves no definitions behind (the document before it is valid, so this is accepted).
    if (typeof r === 'string') e.docs.getState().applyDocument(docs.doc);
    return r;
  } finally {
    e.docs.getState().endGesture();
  }
}

/** Offers definition `id` (with the definitions it uses) as a file. */
export function exportDefinitionFile(doc: SceneDocument, id: string): void {
  const bundle = bundleOf(doc, id);
  if (!bundle) return;
  const name = bundle.definitions[bundle.definitions.length - 1].name;
  downloadText(fileNameFor(name, '.sdfdef.json'), definitionFileText(bundle), 'application/json');
}

/** Reads a definition file into the scene (palette: Custom); a bad file changes nothing and says what and where. */
export async function importDefinitionFile(e: Editor, file: File): Promise<void> {
  const r = parseDefinitionFile(await file.text(), file.name);
  if (!r.ok) return void e.ui.getState().toast(r.message, 'error');
  const merged = mergeBundle(e.docs.getState().doc, r.bundle);
  const reason = e.docs.getState().applyDocument(merged.doc);
  if (reason) return void e.ui.getState().toast(`${file.name}: ${reason}`, 'error');
  const name = merged.doc.definitions?.find((d) => d.id === merged.main)?.name ?? merged.main;
  e.ui.getState().toast(`Imported the definition “${name}” (palette → Custom).`);
}

/** Keeps definition `id` of the scene in the personal library, for other scenes. */
export async function saveDefinitionToLibrary(e: Editor, id: string): Promise<void> {
  const bundle = bundleOf(e.docs.getState().doc, id);
  if (!bundle) return;
  await e.library.addDefinition(bundle);
  const name = bundle.definitions[bundle.definitions.length - 1].name;
  if (!e.library.state.getState().error) e.ui.getState().toast(`Saved “${name}” to your library (palette → Custom).`);
}
