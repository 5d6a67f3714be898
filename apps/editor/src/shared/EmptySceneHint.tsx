import { useMemo } from 'react';
import { useEditor, useSlice } from '../useEditor';
import { emptySceneHint } from './emptyScene';

/**
 * The first step for an empty scene (emptyScene.ts). Over the graph canvas it lets pointer events
 * through, so the canvas under it keeps working; over the viewport it also covers the last image
 * drawn, which belongs to the scene before (New keeps no picture of its own).
 */
export function EmptySceneHint({ place }: { place: 'canvas' | 'viewport' }) {
  const { docs } = useEditor();
  const doc = useSlice(docs, (s) => s.doc);
  const hint = useMemo(() => emptySceneHint(doc), [doc]);
  if (!hint) return null;
  const note = (
    <div
      className={`sg-empty-hint is-${place}`}
      role="note"
      data-testid={place === 'canvas' ? 'empty-scene-hint' : 'viewport-empty-hint'}
    >
      <strong>{hint.title}</strong>
      <span>{hint.text}</span>
      <span className="sg-empty-how">{hint.how}</span>
    </div>
  );
  return place === 'viewport' ? <div className="sg-empty-cover">{note}</div> : note;
}
