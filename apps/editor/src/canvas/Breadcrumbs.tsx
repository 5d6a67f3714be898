import { useEditor, useSlice } from '../useEditor';
import { scopeTitles } from '../store/scope';

/**
 * Where the canvas is while a definition is open: "Scene › Chain link › …", each level a button that
 * goes back up to it (Escape goes up one). Hidden at the scene's own graph.
 */
export function Breadcrumbs() {
  const { docs } = useEditor();
  const path = useSlice(docs, (s) => s.path);
  const doc = useSlice(docs, (s) => s.doc);
  if (path.length === 0) return null;
  const titles = scopeTitles(doc, path);
  return (
    <nav className="sg-breadcrumbs" aria-label="Breadcrumbs">
      {titles.map((title, depth) =>
        depth === titles.length - 1 ? (
          <span key={depth} className="sg-crumb is-current" aria-current="page">
            {title}
          </span>
        ) : (
          <span key={depth}>
            <button type="button" className="sg-crumb" onClick={() => docs.getState().closeDefinition(depth)}>
              {title}
            </button>
            <span className="sg-crumb-sep" aria-hidden>
              ›
            </span>
          </span>
        ),
      )}
      <span className="sg-muted sg-crumb-hint">Editing a definition: every instance changes · Esc: up</span>
    </nav>
  );
}
