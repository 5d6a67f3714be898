import type { Vec3 } from '@sdfgraph/graph';
import type { IrScene, IrValue } from '../types.js';
import { mapArgs, mapShapes } from '../walk.js';

/**
 * Replaces value nodes whose arguments are all constants by their value (computed with the same CPU
 * maths as the GLSL). In uniform mode params are slots, so this mostly pays off with `bake`.
 */
export function foldConstants(scene: IrScene): IrScene {
  const memo = new Map<IrValue, IrValue>();
  const fold = (v: IrValue): IrValue => {
    if (v.t !== 'value') return v;
    const hit = memo.get(v);
    if (hit) return hit;
    const args: Record<string, IrValue> = {};
    let allConst = !v.node.def.usesTime;
    for (const [k, a] of Object.entries(v.node.args)) {
      args[k] = fold(a);
      if (args[k].t !== 'const') allConst = false;
    }
    let out: IrValue;
    if (allConst) {
      const cpuArgs: Record<string, number | Vec3> = {};
      for (const [k, a] of Object.entries(args)) cpuArgs[k] = (a as Extract<IrValue, { t: 'const' }>).value;
      const value = v.node.def.cpu(cpuArgs, { time: 0 });
      out = Number.isFinite(typeof value === 'number' ? value : value[0] + value[1] + value[2])
        ? { t: 'const', value }
        : { t: 'value', node: { ...v.node, args } };
    } else out = { t: 'value', node: { ...v.node, args } };
    memo.set(v, out);
    return out;
  };
  return { ...scene, root: mapShapes(scene.root, (n) => mapArgs(n, fold)) };
}
