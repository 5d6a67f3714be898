import { useMemo, useState, type DragEvent } from 'react';
import { CATEGORIES, KINDS } from '@sdfgraph/compiler';
import { useEditor, useSlice } from '../useEditor';
import { addNodeAtCenter } from '../actions';
import { KIND_DRAG_TYPE } from '../shared/dragTypes';
import { CustomSection } from './CustomSection';
import { NewGlslNodeButton } from './NewGlslNodeButton';
import { CATEGORY_COLORS } from '../shared/portStyle';

const CATEGORY_TITLES: Record<string, string> = {
  primitives: 'Primitives',
  fractals: 'Fractals',
  combine: 'Combine',
  domain: 'Domain',
  material: 'Material',
  values: 'Values',
};

/** Node kinds grouped by category, searchable; click (or Enter) adds at the view centre, drag drops. */
export function Palette() {
  const editor = useEditor();
  const groups = useSlice(editor.library.state, (s) => s.groups);
  const definitions = useSlice(editor.docs, (s) => s.doc.definitions);
  const [query, setQuery] = useState('');
  const q = query.trim().toLowerCase();
  const sections = useMemo(
    () =>
      CATEGORIES.filter((c) => c !== 'output').map((c) => ({
        category: c,
        kinds: KINDS.filter(
          (k) =>
            k.category === c &&
            (!q ||
              k.title.toLowerCase().includes(q) ||
              k.id.toLowerCase().includes(q) ||
              k.doc.toLowerCase().includes(q)),
        ),
      })),
    [q],
  );
  const shownGroups = [...groups, ...(definitions ?? [])].filter((g) => !q || g.name.toLowerCase().includes(q));
  const drag = (type: string, value: string) => (e: DragEvent) => {
    e.dataTransfer.setData(type, value);
    e.dataTransfer.effectAllowed = 'copy';
  };
  return (
    <nav className="sg-palette" aria-label="Node palette">
      <input
        type="search"
        className="sg-palette-search"
        placeholder="Search nodes  ( / )"
        aria-label="Search nodes"
        value={query}
        onChange={(e) => setQuery(e.target.value)}
        onKeyDown={(e) => {
          if (e.key === 'Escape') setQuery('');
          if (e.key === 'Enter') {
            const first = sections.flatMap((s) => s.kinds)[0];
            if (first) addNodeAtCenter(editor, first.id);
          }
        }}
        id="sg-palette-search"
      />
      <div className="sg-palette-list">
        {sections.map(
          (s) =>
            s.kinds.length > 0 && (
              <section key={s.category} className="sg-palette-group">
                <h3 style={{ borderLeftColor: CATEGORY_COLORS[s.category] }}>
                  {CATEGORY_TITLES[s.category] ?? s.category}
                </h3>
                {s.kinds.map((k) => (
                  <button
                    key={k.id}
                    type="button"
                    className="sg-palette-item"
                    title={`${k.doc}\n${k.id}`}
                    draggable
                    onDragStart={drag(KIND_DRAG_TYPE, k.id)}
                    onClick={() => addNodeAtCenter(editor, k.id)}
                  >
                    {k.title}
                  </button>
                ))}
              </section>
            ),
        )}
        <CustomSection query={query} actions={<NewGlslNodeButton />} />
        {q && sections.every((s) => s.kinds.length === 0) && shownGroups.length === 0 && (
          <p className="sg-muted sg-pad">No node matches “{query}”.</p>
        )}
      </div>
    </nav>
  );
}
