import type { IrScene, IrShape, IrValue, IrValueNode } from '../types.js';
import { mapShapes } from '../walk.js';

/**
 * Hash-conses structurally identical subtrees (same kind, same arguments, same children) into one
 * node, so the emitter evaluates each once per point. Identity comes from structure, never from ids.
 */
export function shareCommon(scene: IrScene): IrScene {
  const ids = new Map<IrShape, number>();
  const table = new Map<string, IrShape>();
  const valueKey = (v: IrValue): string => {
    if (v.t === 'slot') return `s${v.index}.${v.component}`;
    if (v.t === 'const') return `c${JSON.stringify(v.value)}`;
    // A param means the instance's value, so it is one key per definition and param, whichever instance.
    if (v.t === 'param') return `p${JSON.stringify(v.def)}.${v.index}`;
    return `v${valueId(v.node)}`;
  };
  // Value nodes are numbered by structure too. Spelling a value's whole expression into its key doubled
  // the key per level when a value feeds both inputs of the next (exponential time and memory).
  const valueIds = new Map<IrValueNode, number>();
  const valueTable = new Map<string, number>();
  const valueId = (node: IrValueNode): number => {
    const known = valueIds.get(node);
    if (known !== undefined) return known;
    const key = `${node.def.id}(${argsKey(node.args)})`;
    let id = valueTable.get(key);
    if (id === undefined) valueTable.set(key, (id = valueTable.size));
    valueIds.set(node, id);
    return id;
  };
  const argsKey = (args: Record<string, IrValue>): string =>
    Object.entries(args)
      .map(([k, v]) => `${k}=${valueKey(v)}`)
      .join(',');
  const root = mapShapes(scene.root, (node) => {
    let key: string;
    switch (node.op) {
      case 'empty':
        key = 'empty';
        break;
      case 'primitive':
        key = `${node.def.id}(${argsKey(node.args)})`;
        break;
      case 'domain':
      case 'material':
        key = `${node.def.id}(${argsKey(node.args)})[${ids.get(node.child)}]`;
        break;
      case 'combine':
        key = `${node.def.id}(${argsKey(node.args)})[${ids.get(node.a)},${ids.get(node.b)}]`;
        break;
      case 'union':
        key = `union[${node.children.map((c) => ids.get(c)).join(',')}]`;
        break;
      case 'call':
        key = `call${JSON.stringify(node.def.id)}(${argsKey(node.args)})[${node.inputs.map((c) => ids.get(c)).join(',')}]`;
        break;
      case 'input':
        key = `input${JSON.stringify(node.def)}.${node.index}`;
        break;
    }
    const hit = table.get(key);
    if (hit) return hit;
    table.set(key, node);
    ids.set(node, ids.size);
    return node;
  });
  return { ...scene, root };
}
