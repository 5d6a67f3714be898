/** DataTransfer types for dragging palette entries onto the canvas. */
export const KIND_DRAG_TYPE = 'application/x-sdfgraph-kind';
export const GROUP_DRAG_TYPE = 'application/x-sdfgraph-group';
