import { CATALOG } from '@sdfgraph/compiler';
import type { Catalog, SceneDocument } from '@sdfgraph/graph';
import type { Editor } from '../editor';
import { useEditor, useSlice } from '../useEditor';
import { scopeCatalog } from '../store/scope';

/** The graph the canvas shows (the scene's, or an open definition's) and the kinds it may hold. */
export function useScope(): { graph: SceneDocument; catalog: Catalog; path: string[] } {
  const { docs } = useEditor();
  const graph = useSlice(docs, (s) => s.graph);
  const doc = useSlice(docs, (s) => s.doc);
  const path = useSlice(docs, (s) => s.path);
  return { graph, catalog: scopeCatalog(CATALOG, doc, path), path };
}

/** The kinds of the graph open now, outside React (actions, event handlers). */
export function currentCatalog(editor: Editor): Catalog {
  const { doc, path } = editor.docs.getState();
  return scopeCatalog(CATALOG, doc, path);
}
