/** DataTransfer types for dragging palette entries onto the canvas. */
export const KIND_DRAG_TYPE = 'application/x-sdfgraph-kind';
export const GROUP_DRAG_TYPE = 'application/x-sdfgraph-group';
/** A definition of the scene (the value is its id). */
export const DEFINITION_DRAG_TYPE = 'application/x-sdfgraph-definition';
/** A definition of the personal library (the value is its library key). */
export const SAVED_DEFINITION_DRAG_TYPE = 'application/x-sdfgraph-saved-definition';
