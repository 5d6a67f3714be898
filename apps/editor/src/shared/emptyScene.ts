import type { SceneDocument } from '@sdfgraph/graph';

/** What an empty scene tells a newcomer to do first: a title, the step, and how. */
export interface EmptySceneHint {
  title: string;
  text: string;
  how: string;
}

const HOW =
  'Drag from the shape’s output dot (on its right) to the input dot of Scene Output, or pick it in the Inspector’s Inputs.';

/**
 * The first step for a scene whose Scene Output has nothing connected (after New, or once its
 * wire is deleted), or null when a shape reaches the output. With no other node the step is to add
 * one from the palette; with nodes already there it is to wire one to the output.
 */
export function emptySceneHint(doc: Pick<SceneDocument, 'nodes' | 'edges' | 'output'>): EmptySceneHint | null {
  if (doc.edges.some((e) => e.to.node === doc.output)) return null;
  const others = doc.nodes.filter((n) => n.id !== doc.output).length;
  if (others === 0) {
    return {
      title: 'Empty scene',
      text: 'Add a shape from the palette on the left (Sphere or Box, under Primitives), then connect it to Scene Output.',
      how: HOW,
    };
  }
  return {
    title: 'Nothing connected to Scene Output',
    text: 'Connect a shape to Scene Output to see it here.',
    how: HOW,
  };
}
