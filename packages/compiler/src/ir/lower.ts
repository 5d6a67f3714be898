import {
  definitionIdOf,
  definitionParamSpec,
  PARAM_KIND,
  SHAPE_KIND,
  type Diagnostic,
  type GraphEdge,
  type GraphNode,
  type ParamSpec,
  type SceneDocument,
} from '@sdfgraph/graph';
import { getKind } from '../kinds/registry.js';
import { encodeParam, isVectorParam } from './encode.js';
import { lowerCustom } from './custom.js';
import type { IrDefinition, IrScene, IrShape, IrValue, IrValueNode } from './types.js';

/** Options for lowering. */
export interface LowerOptions {
  /** Inline current param values as constants instead of allocating uniform slots. */
  bake: boolean;
}

/** What one lowering shares across the scene graph and every definition graph. */
interface LowerContext {
  doc: SceneDocument;
  options: LowerOptions;
  diagnostics: Diagnostic[];
  slots: IrScene['slots'];
  alloc: { floatSlot: number; floatComponent: number; vecCount: number };
  usesTime: boolean;
  /** Definitions lowered so far (null: refused, its diagnostics are out), by id. */
  defs: Map<string, IrDefinition | null>;
}

/** One graph being lowered: the scene's, or a definition's (then `def` is set and paths start with `definitions[i].graph.`). */
interface GraphScope {
  nodes: readonly GraphNode[];
  edges: readonly GraphEdge[];
  /** Prefix of diagnostics' paths: '' for the scene, `definitions[2].graph.` inside a definition. */
  path: string;
  def: IrDefinition | null;
}

/**
 * Lowers a validated document to IR, starting at the output node (so unreachable nodes are dropped).
 * Uniform slots are allocated in a fixed walk order, so the same graph always yields the same layout
 * and a param value never affects it. Each definition an instance uses is lowered once (its body
 * shared by every instance: see IrCall); the params of nodes inside a definition get slots of their
 * own (tagged with the definition), so editing a value inside a definition does not recompile either.
 */
export function lowerGraph(doc: SceneDocument, options: LowerOptions): { scene: IrScene; diagnostics: Diagnostic[] } {
  const ctx: LowerContext = {
    doc,
    options,
    diagnostics: [],
    slots: [],
    alloc: { floatSlot: -1, floatComponent: 4, vecCount: 0 },
    usesTime: false,
    defs: new Map(),
  };
  const root = lowerBody(ctx, { nodes: doc.nodes, edges: doc.edges, path: '', def: null }, doc.output, 'Scene Output');
  const { diagnostics } = ctx;
  if (root.op === 'empty' && !diagnostics.some((d) => d.severity === 'error')) {
    const out = doc.nodes.find((n) => n.id === doc.output)!;
    const unconnected = diagnostics.findIndex((d) => d.nodeId === out.id && d.code === 'unconnected-input');
    if (unconnected >= 0) diagnostics.splice(unconnected, 1);
    diagnostics.push({
      severity: 'error',
      code: 'no-scene',
      path: 'output',
      nodeId: out.id,
      message: 'Nothing is connected to the Scene Output node; connect a shape to see a scene.',
    });
  }
  return {
    scene: { root, paramVec4Count: ctx.alloc.vecCount, slots: ctx.slots, usesTime: ctx.usesTime },
    diagnostics,
  };
}

/** Instance kinds' params per document, made once (the CPU side asks for them at every point). */
const instanceParams = new WeakMap<SceneDocument, Map<string, readonly ParamSpec[]>>();

/** The params a node's kind declares: a built-in's, or for an instance its definition's. */
export function kindParams(doc: SceneDocument, kind: string): readonly ParamSpec[] {
  const builtin = getKind(kind);
  if (builtin) return builtin.params;
  let known = instanceParams.get(doc);
  if (!known) instanceParams.set(doc, (known = new Map()));
  let params = known.get(kind);
  if (!params) {
    const id = definitionIdOf(kind);
    params = doc.definitions?.find((d) => d.id === id)?.params.map(definitionParamSpec) ?? [];
    known.set(kind, params);
  }
  return params;
}

/** Lowers one definition (once per compile); null when it is refused (its diagnostics are in ctx). */
function lowerDefinition(ctx: LowerContext, id: string): IrDefinition | null {
  if (ctx.defs.has(id)) return ctx.defs.get(id)!;
  const index = (ctx.doc.definitions ?? []).findIndex((d) => d.id === id);
  const def = ctx.doc.definitions![index];
  const ir: IrDefinition = {
    id,
    params: def.params.map((p) => ({ name: p.name, type: p.type === 'float' ? 'float' : 'vec3' })),
    shapes: [...def.shapes],
    body: { kind: 'graph', root: { op: 'empty', id } },
  };
  // Validation refuses cycles; marking the definition first keeps a missed one from recursing forever.
  ctx.defs.set(id, null);
  if (def.graph) {
    const { nodes, edges, output } = def.graph;
    const scope: GraphScope = { nodes, edges, path: `definitions[${index}].graph.`, def: ir };
    ir.body = { kind: 'graph', root: lowerBody(ctx, scope, output, `definition "${def.name}"`) };
  } else {
    const custom = lowerCustom(def, `definitions[${index}]`);
    if (!custom.ok) {
      ctx.diagnostics.push(...custom.diagnostics);
      return null;
    }
    ir.body = { kind: 'custom', shape: custom.shape };
  }
  ctx.defs.set(id, ir);
  return ir;
}

/** Lowers the shape feeding the `shape` input of node `outputId` in one graph. */
function lowerBody(ctx: LowerContext, scope: GraphScope, outputId: string, outputTitle: string): IrShape {
  const { options, diagnostics } = ctx;
  const nodes = new Map<string, GraphNode>(scope.nodes.map((n) => [n.id, n]));
  const incoming = new Map<string, GraphEdge[]>();
  for (const e of scope.edges) {
    const key = `${e.to.node}\u0000${e.to.port}`;
    const list = incoming.get(key);
    if (list) list.push(e);
    else incoming.set(key, [e]);
  }
  const inputsOf = (id: string, port: string): GraphEdge[] => incoming.get(`${id}\u0000${port}`) ?? [];
  const pathOf = (node: GraphNode) => `${scope.path}nodes[${scope.nodes.indexOf(node)}]`;
  const shapes = new Map<string, IrShape>();
  const values = new Map<string, IrValue>();
  const definition = scope.def?.id;

  const allocate = (type: 'float' | 'vec3', nodeId: string, param: string): IrValue => {
    const a = ctx.alloc;
    let index: number;
    let component = 0;
    if (type === 'vec3') index = a.vecCount++;
    else {
      if (a.floatComponent >= 4) {
        a.floatSlot = a.vecCount++;
        a.floatComponent = 0;
      }
      index = a.floatSlot;
      component = a.floatComponent++;
    }
    const slot = { t: 'slot' as const, type, index, component, nodeId, param, ...(definition ? { definition } : {}) };
    ctx.slots.push(slot);
    return slot;
  };

  const argsOf = (node: GraphNode, params: readonly ParamSpec[]): Record<string, IrValue> => {
    const args: Record<string, IrValue> = {};
    for (const spec of params) {
      const driver = inputsOf(node.id, spec.name)[0];
      if (driver) args[spec.name] = lowerValue(driver.from.node);
      else if (options.bake) args[spec.name] = { t: 'const', value: encodeParam(spec, node.params[spec.name]) };
      else args[spec.name] = allocate(isVectorParam(spec) ? 'vec3' : 'float', node.id, spec.name);
    }
    return args;
  };

  const lowerValue = (id: string): IrValue => {
    const cached = values.get(id);
    if (cached) return cached;
    const node = nodes.get(id)!;
    let lowered: IrValue;
    if (node.kind === PARAM_KIND && scope.def) {
      const index = scope.def.params.findIndex((p) => p.name === node.params.name);
      lowered = { t: 'param', type: scope.def.params[index].type, def: scope.def.id, index };
    } else {
      const def = getKind(node.kind);
      if (!def || def.role !== 'value') throw new Error(`internal: node ${id} is not a value node`);
      if (def.usesTime) ctx.usesTime = true;
      const valueNode: IrValueNode = { id, def, args: argsOf(node, def.params) };
      lowered = { t: 'value', node: valueNode };
    }
    values.set(id, lowered);
    return lowered;
  };

  const lowerInput = (owner: GraphNode, port: string, title: string): IrShape => {
    const edge = inputsOf(owner.id, port)[0];
    if (!edge) {
      diagnostics.push({
        severity: 'warning',
        code: 'unconnected-input',
        path: pathOf(owner),
        nodeId: owner.id,
        message: `Input "${port}" of ${title} "${owner.id}" is not connected; it is treated as empty.`,
      });
      return { op: 'empty', id: owner.id };
    }
    return lowerShape(edge.from.node);
  };

  const lowerInstance = (node: GraphNode, defId: string): IrShape => {
    const def = lowerDefinition(ctx, defId);
    if (!def) return { op: 'empty', id: node.id };
    const params = kindParams(ctx.doc, node.kind);
    const title = `instance of "${defId}"`;
    return {
      op: 'call',
      id: node.id,
      def,
      args: argsOf(node, params),
      inputs: def.shapes.map((s) => lowerInput(node, s, title)),
    };
  };

  const lowerShape = (id: string): IrShape => {
    const cached = shapes.get(id);
    if (cached) return cached;
    const node = nodes.get(id)!;
    const defId = definitionIdOf(node.kind);
    let shape: IrShape;
    if (defId !== null) shape = lowerInstance(node, defId);
    else if (node.kind === SHAPE_KIND && scope.def) {
      const index = scope.def.shapes.indexOf(String(node.params.name));
      shape = { op: 'input', id, def: scope.def.id, index };
    } else shape = lowerBuiltin(node);
    shapes.set(id, shape);
    return shape;
  };

  const lowerBuiltin = (node: GraphNode): IrShape => {
    const id = node.id;
    const def = getKind(node.kind);
    if (!def) throw new Error(`internal: unknown kind ${node.kind}`);
    switch (def.role) {
      case 'primitive':
        return { op: 'primitive', id, def, args: argsOf(node, def.params) };
      case 'domain':
        return { op: 'domain', id, def, args: argsOf(node, def.params), child: lowerInput(node, 'shape', def.title) };
      case 'material':
        return { op: 'material', id, def, args: argsOf(node, def.params), child: lowerInput(node, 'shape', def.title) };
      case 'combine': {
        if (def.hardUnion) {
          return { op: 'union', id, children: [lowerInput(node, 'a', def.title), lowerInput(node, 'b', def.title)] };
        }
        const args = argsOf(node, def.params);
        return {
          op: 'combine',
          id,
          def,
          args,
          a: lowerInput(node, 'a', def.title),
          b: lowerInput(node, 'b', def.title),
        };
      }
      case 'union':
        return { op: 'union', id, children: inputsOf(id, 'shapes').map((e) => lowerShape(e.from.node)) };
      default:
        throw new Error(`internal: node ${id} (${def.role}) cannot produce a shape`);
    }
  };

  const out = nodes.get(outputId)!;
  return lowerInput(out, 'shape', outputTitle);
}
