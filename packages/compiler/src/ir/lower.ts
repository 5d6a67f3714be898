import type { Diagnostic, GraphEdge, GraphNode, SceneDocument } from '@sdfgraph/graph';
import { getKind } from '../kinds/registry.js';
import type { KindDef } from '../kinds/types.js';
import { encodeParam, isVectorParam } from './encode.js';
import type { IrScene, IrShape, IrValue, IrValueNode } from './types.js';

/** Options for lowering. */
export interface LowerOptions {
  /** Inline current param values as constants instead of allocating uniform slots. */
  bake: boolean;
}

/**
 * Lowers a validated document to IR, starting at the output node (so unreachable nodes are dropped).
 * Uniform slots are allocated in a fixed walk order, so the same graph always yields the same layout
 * and a param value never affects it.
 */
export function lowerGraph(doc: SceneDocument, options: LowerOptions): { scene: IrScene; diagnostics: Diagnostic[] } {
  const nodes = new Map<string, GraphNode>(doc.nodes.map((n) => [n.id, n]));
  const incoming = new Map<string, GraphEdge[]>();
  for (const e of doc.edges) {
    const key = `${e.to.node}\u0000${e.to.port}`;
    const list = incoming.get(key);
    if (list) list.push(e);
    else incoming.set(key, [e]);
  }
  const inputsOf = (id: string, port: string): GraphEdge[] => incoming.get(`${id}\u0000${port}`) ?? [];
  const diagnostics: Diagnostic[] = [];
  const slots: IrScene['slots'] = [];
  let floatSlot = -1;
  let floatComponent = 4;
  let vecCount = 0;
  let usesTime = false;
  const shapes = new Map<string, IrShape>();
  const values = new Map<string, IrValueNode>();

  const allocate = (type: 'float' | 'vec3', nodeId: string, param: string): IrValue => {
    let index: number;
    let component = 0;
    if (type === 'vec3') index = vecCount++;
    else {
      if (floatComponent >= 4) {
        floatSlot = vecCount++;
        floatComponent = 0;
      }
      index = floatSlot;
      component = floatComponent++;
    }
    const slot = { t: 'slot' as const, type, index, component, nodeId, param };
    slots.push(slot);
    return slot;
  };

  const argsOf = (node: GraphNode, def: KindDef): Record<string, IrValue> => {
    const args: Record<string, IrValue> = {};
    for (const spec of def.params) {
      const driver = inputsOf(node.id, spec.name)[0];
      if (driver) args[spec.name] = { t: 'value', node: lowerValue(driver.from.node) };
      else if (options.bake) args[spec.name] = { t: 'const', value: encodeParam(spec, node.params[spec.name]) };
      else args[spec.name] = allocate(isVectorParam(spec) ? 'vec3' : 'float', node.id, spec.name);
    }
    return args;
  };

  const lowerValue = (id: string): IrValueNode => {
    const cached = values.get(id);
    if (cached) return cached;
    const node = nodes.get(id)!;
    const def = getKind(node.kind);
    if (!def || def.role !== 'value') throw new Error(`internal: node ${id} is not a value node`);
    if (def.usesTime) usesTime = true;
    const lowered: IrValueNode = { id, def, args: argsOf(node, def) };
    values.set(id, lowered);
    return lowered;
  };

  const lowerInput = (owner: GraphNode, port: string, title: string): IrShape => {
    const edge = inputsOf(owner.id, port)[0];
    if (!edge) {
      diagnostics.push({
        severity: 'warning',
        code: 'unconnected-input',
        path: `nodes[${doc.nodes.indexOf(owner)}]`,
        nodeId: owner.id,
        message: `Input "${port}" of ${title} "${owner.id}" is not connected; it is treated as empty.`,
      });
      return { op: 'empty', id: owner.id };
    }
    return lowerShape(edge.from.node);
  };

  const lowerShape = (id: string): IrShape => {
    const cached = shapes.get(id);
    if (cached) return cached;
    const node = nodes.get(id)!;
    const def = getKind(node.kind);
    if (!def) throw new Error(`internal: unknown kind ${node.kind}`);
    let shape: IrShape;
    switch (def.role) {
      case 'primitive':
        shape = { op: 'primitive', id, def, args: argsOf(node, def) };
        break;
      case 'domain':
        shape = { op: 'domain', id, def, args: argsOf(node, def), child: lowerInput(node, 'shape', def.title) };
        break;
      case 'material':
        shape = { op: 'material', id, def, args: argsOf(node, def), child: lowerInput(node, 'shape', def.title) };
        break;
      case 'combine':
        if (def.hardUnion) {
          shape = { op: 'union', id, children: [lowerInput(node, 'a', def.title), lowerInput(node, 'b', def.title)] };
        } else {
          const args = argsOf(node, def);
          shape = {
            op: 'combine',
            id,
            def,
            args,
            a: lowerInput(node, 'a', def.title),
            b: lowerInput(node, 'b', def.title),
          };
        }
        break;
      case 'union':
        shape = { op: 'union', id, children: inputsOf(id, 'shapes').map((e) => lowerShape(e.from.node)) };
        break;
      default:
        throw new Error(`internal: node ${id} (${def.role}) cannot produce a shape`);
    }
    shapes.set(id, shape);
    return shape;
  };

  const out = nodes.get(doc.output)!;
  const root = lowerInput(out, 'shape', 'Scene Output');
  if (root.op === 'empty') {
    diagnostics.pop();
    diagnostics.push({
      severity: 'error',
      code: 'no-scene',
      path: 'output',
      nodeId: out.id,
      message: 'Nothing is connected to the Scene Output node; connect a shape to see a scene.',
    });
  }
  return { scene: { root, paramVec4Count: vecCount, slots, usesTime }, diagnostics };
}
