import type { Animation } from './animation.js';
import type { Definition } from './definitions/types.js';
import type { Light } from './lights.js';

/**
 * The sdfgraph scene document: a flat list of nodes and edges plus an output node.
 * These types are the contract between the format, the compiler and the editor.
 */

/** A three-component value: a point, a direction or an RGB colour (components 0..1). */
export type Vec3 = [number, number, number];

/** The value types that can flow along an edge. */
export type PortType = 'sdf' | 'float' | 'vec3' | 'color';

/** A stored param value. Enums are stored by option name; colours as linear RGB 0..1. */
export type ParamValue = number | boolean | string | Vec3;

/** One node instance in a document. */
export interface GraphNode {
  id: string;
  kind: string;
  params: Record<string, ParamValue>;
  position: { x: number; y: number };
  label?: string;
  color?: string;
}

/** One end of an edge. */
export interface PortRef {
  node: string;
  port: string;
}

/** A directed edge from an output port to an input port. */
export interface GraphEdge {
  from: PortRef;
  to: PortRef;
}

/** The view a scene opens with. */
export interface CameraSettings {
  eye: Vec3;
  target: Vec3;
  up?: Vec3;
  fov?: number;
}

/** Renderer options saved with the scene; keys the renderer does not know are rejected by validation. */
export type RenderSettings = Record<string, number | boolean | string | Vec3>;

/** The whole document as stored on disk (`*.sdfgraph.json`). */
export interface SceneDocument {
  format: 'sdfgraph';
  version: number;
  name?: string;
  nodes: GraphNode[];
  edges: GraphEdge[];
  output: string;
  camera?: CameraSettings;
  render?: RenderSettings;
  /** User definitions (version 2): subgraphs and GLSL functions used by `def.<id>` instance nodes. */
  definitions?: Definition[];
  /** Keyframed tracks on params and the camera (version 2); `applyAnimation` samples them. */
  animation?: Animation;
  /** Up to four lights (version 2); absent = the render block's single light. */
  lights?: Light[];
}

/** One problem found in a document, with where it is and a sentence a user understands. */
export interface Diagnostic {
  severity: 'error' | 'warning';
  /** A stable machine-readable code, e.g. `unknown-kind`. */
  code: string;
  /** JSON path into the document, e.g. `nodes[3].params.radius`. */
  path: string;
  /** The node the problem belongs to, when there is one. */
  nodeId?: string;
  /** The definition whose graph holds the problem (then `nodeId` is a node of that graph), when there is one. */
  definition?: string;
  message: string;
}

/** Result of an operation that can fail with diagnostics. */
export type Result<T> = { ok: true; value: T; warnings: Diagnostic[] } | { ok: false; errors: Diagnostic[] };
