import {
  CURRENT_VERSION,
  defaultParams,
  type Catalog,
  type CameraSettings,
  type DefinitionGraph,
  type GraphEdge,
  type GraphNode,
  type ParamValue,
  type RenderSettings,
  type SceneDocument,
} from '@sdfgraph/graph';
import { CATALOG } from '@sdfgraph/compiler';

/** A handle to a node being built; `.id` is its document id. */
export interface Ref {
  id: string;
}

/**
 * Builds preset documents readably: nodes get short ids, params not given take the catalog's
 * defaults, and positions come from a layered layout so the graph reads left to right in the editor.
 */
export class SceneBuilder {
  private nodes: GraphNode[] = [];
  private edges: GraphEdge[] = [];
  private counters = new Map<string, number>();

  /**
   * @param name the scene's (or definition's) name, for error messages
   * @param catalog the kinds it may use: the built-ins, or with definitions `documentCatalog` (scene) or
   *   `definitionCatalog` (inside a definition: `def.param`, `def.shape`, `def.output`)
   */
  constructor(
    private readonly name: string,
    private readonly catalog: Catalog = CATALOG,
  ) {}

  /** Adds a node of `kind`; params not given take their defaults, unknown names are a mistake. */
  node(kind: string, given: Record<string, ParamValue> = {}, label?: string): Ref {
    const sig = this.catalog.get(kind);
    if (!sig) throw new Error(`preset ${this.name}: unknown kind ${kind}`);
    for (const name of Object.keys(given))
      if (!sig.params.some((p) => p.name === name))
        throw new Error(`preset ${this.name}: ${kind} has no param ${name}`);
    const params = { ...defaultParams(sig), ...given };
    const base = kind.split('.')[1];
    const n = (this.counters.get(base) ?? 0) + 1;
    this.counters.set(base, n);
    const id = `${base}${n}`;
    this.nodes.push({ id, kind, params, position: { x: 0, y: 0 }, ...(label ? { label } : {}) });
    return { id };
  }

  /** Connects `from`'s output to `port` of `to`; returns `to` for chaining. */
  connect(from: Ref, to: Ref, port: string): Ref {
    this.edges.push({ from: { node: from.id, port: 'out' }, to: { node: to.id, port } });
    return to;
  }

  /** Wraps `child` in a one-input node (domain operator or material). */
  wrap(kind: string, params: Record<string, ParamValue>, child: Ref, label?: string): Ref {
    return this.connect(child, this.node(kind, params, label), 'shape');
  }

  /** Combines two shapes with a binary combinator. */
  combine(kind: string, params: Record<string, ParamValue>, a: Ref, b: Ref): Ref {
    const n = this.node(kind, params);
    this.connect(a, n, 'a');
    return this.connect(b, n, 'b');
  }

  /** A hard union of many shapes. */
  union(...shapes: Ref[]): Ref {
    const n = this.node('op.unionN');
    for (const s of shapes) this.connect(s, n, 'shapes');
    return n;
  }

  /** Finishes the document with `root` connected to the scene output. */
  build(root: Ref, camera: CameraSettings, render?: RenderSettings): SceneDocument {
    const out = this.node('scene.output');
    this.connect(root, out, 'shape');
    this.layout(out.id);
    return {
      format: 'sdfgraph',
      // Nodes get every param of the current catalog (defaultParams), so the document is of the current version.
      version: CURRENT_VERSION,
      name: this.name,
      nodes: this.nodes,
      edges: this.edges,
      output: out.id,
      camera,
      ...(render ? { render } : {}),
    };
  }

  /** Finishes a definition's graph with `root` connected to its `def.output` node. */
  graph(root: Ref): DefinitionGraph {
    const out = this.node('def.output');
    this.connect(root, out, 'shape');
    this.layout(out.id);
    return { nodes: this.nodes, edges: this.edges, output: out.id };
  }

  /** Columns by longest distance to the output; rows in insertion order. */
  private layout(outputId: string): void {
    const depth = new Map<string, number>([[outputId, 0]]);
    for (let changed = true; changed;) {
      changed = false;
      for (const e of this.edges) {
        const d = depth.get(e.to.node);
        if (d !== undefined && (depth.get(e.from.node) ?? -1) < d + 1) {
          depth.set(e.from.node, d + 1);
          changed = true;
        }
      }
    }
    const maxDepth = Math.max(...depth.values());
    const rows = new Map<number, number>();
    for (const n of this.nodes) {
      const d = depth.get(n.id) ?? maxDepth + 1;
      const row = rows.get(d) ?? 0;
      rows.set(d, row + 1);
      n.position = { x: (maxDepth - d) * 240, y: row * 150 };
    }
  }
}

/** A ground plane at height y, with a checker-free matte material. */
export function ground(b: SceneBuilder, y = 0, color: [number, number, number] = [0.55, 0.55, 0.58]): Ref {
  const plane = b.node('sdf.plane', { normal: [0, 1, 0], offset: y }, 'Ground');
  return b.wrap('mat.material', { color, reflectivity: 0 }, plane);
}
