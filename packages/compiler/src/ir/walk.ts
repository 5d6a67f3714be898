import type { IrDefinition, IrShape, IrValue, IrValueNode } from './types.js';

/**
 * Rebuilds a shape DAG bottom-up with `fn`, visiting each distinct node once (sharing is preserved).
 * A definition's graph body is rebuilt too, once per definition, so every instance keeps sharing one body.
 */
export function mapShapes(root: IrShape, fn: (node: IrShape) => IrShape): IrShape {
  const done = new Map<IrShape, IrShape>();
  const defs = new Map<IrDefinition, IrDefinition>();
  const visitDef = (def: IrDefinition): IrDefinition => {
    let rebuilt = defs.get(def);
    if (!rebuilt) {
      rebuilt = def.body.kind === 'graph' ? { ...def, body: { kind: 'graph', root: visit(def.body.root) } } : def;
      defs.set(def, rebuilt);
    }
    return rebuilt;
  };
  const visit = (node: IrShape): IrShape => {
    const hit = done.get(node);
    if (hit) return hit;
    let rebuilt: IrShape;
    switch (node.op) {
      case 'domain':
      case 'material':
        rebuilt = { ...node, child: visit(node.child) };
        break;
      case 'combine':
        rebuilt = { ...node, a: visit(node.a), b: visit(node.b) };
        break;
      case 'union':
        rebuilt = { ...node, children: node.children.map(visit) };
        break;
      case 'call':
        rebuilt = { ...node, def: visitDef(node.def), inputs: node.inputs.map(visit) };
        break;
      default:
        rebuilt = node;
    }
    const result = fn(rebuilt);
    done.set(node, result);
    return result;
  };
  return visit(root);
}

/** Rebuilds the argument record of a shape with `fn` applied to each value. */
export function mapArgs(node: IrShape, fn: (v: IrValue) => IrValue): IrShape {
  if (node.op === 'empty' || node.op === 'union' || node.op === 'input') return node;
  const args: Record<string, IrValue> = {};
  for (const [k, v] of Object.entries(node.args)) args[k] = fn(v);
  return { ...node, args } as IrShape;
}

/** The shapes a shape evaluates directly at its own level (a call's shape inputs, not its definition's body). */
export function childrenOf(s: IrShape): readonly IrShape[] {
  switch (s.op) {
    case 'domain':
    case 'material':
      return [s.child];
    case 'combine':
      return [s.a, s.b];
    case 'union':
      return s.children;
    case 'call':
      return s.inputs;
    default:
      return [];
  }
}

/** The graph bodies of every definition reachable from `root` (through nested instances too), each once. */
export function definitionsOf(root: IrShape): IrDefinition[] {
  const found = new Set<IrDefinition>();
  const seen = new Set<IrShape>();
  const stack = [root];
  while (stack.length > 0) {
    const s = stack.pop()!;
    if (seen.has(s)) continue;
    seen.add(s);
    stack.push(...childrenOf(s));
    if (s.op === 'call' && !found.has(s.def)) {
      found.add(s.def);
      if (s.def.body.kind === 'graph') stack.push(s.def.body.root);
    }
  }
  return [...found];
}

/**
 * Whether a value depends on the instance it is evaluated for (a definition's param). Remembered per value
 * node: a value used twice per level of a chain would otherwise be visited 2^n times.
 */
function openValue(v: IrValue, memo: Map<IrValueNode, boolean>): boolean {
  if (v.t === 'param') return true;
  if (v.t !== 'value') return false;
  let open = memo.get(v.node);
  if (open === undefined) {
    open = Object.values(v.node.args).some((a) => openValue(a, memo));
    memo.set(v.node, open);
  }
  return open;
}

/**
 * The shapes, at any depth (definition bodies included), whose value depends on the instance they are
 * evaluated for: a shape input, a definition param, or a child that does.
 */
export function openShapes(root: IrShape): Set<IrShape> {
  const open = new Set<IrShape>();
  const known = new Map<IrShape, boolean>();
  const values = new Map<IrValueNode, boolean>();
  const visit = (s: IrShape): boolean => {
    const hit = known.get(s);
    if (hit !== undefined) return hit;
    known.set(s, false);
    let result = s.op === 'input';
    if ('args' in s && Object.values(s.args).some((v) => openValue(v, values))) result = true;
    for (const c of childrenOf(s)) if (visit(c)) result = true;
    if (s.op === 'call' && s.def.body.kind === 'graph') visit(s.def.body.root);
    known.set(s, result);
    if (result) open.add(s);
    return result;
  };
  visit(root);
  return open;
}
