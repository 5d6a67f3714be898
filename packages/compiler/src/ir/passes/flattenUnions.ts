import type { IrScene } from '../types.js';
import { mapShapes } from '../walk.js';

/**
 * Flattens unions: unions of unions become one n-ary union so that its children can be culled
 * together; empty (unconnected) inputs drop out, and a union left with one child is that child.
 * (No dead-code pass is needed: nodes unreachable from the output never enter the IR, since lowering
 * starts at the output.)
 */
export function flattenUnions(scene: IrScene): IrScene {
  const root = mapShapes(scene.root, (node) => {
    if (node.op !== 'union') return node;
    const children = node.children.flatMap((c) => (c.op === 'union' ? c.children : c.op === 'empty' ? [] : [c]));
    if (children.length === 0) return { op: 'empty', id: node.id };
    if (children.length === 1) return children[0];
    return { ...node, children };
  });
  return { ...scene, root };
}
