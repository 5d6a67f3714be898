import {
  defaultParams,
  inputPorts,
  type GraphEdge,
  type GraphNode,
  type ParamSpec,
  type SceneDocument,
} from '@sdfgraph/graph';
import { CATALOG, KINDS } from '@sdfgraph/compiler';
import type { Rng } from './random.js';

/*
 * Document-level mutations for the fuzz suite. Each takes a fresh clone of a valid document and
 * breaks (or, for the `valid` ones, extends) it in one way; the oracle then checks that validation
 * and compilation either accept it or explain the problem.
 */

/** A document as plain data that mutations may break in any way. */
export type Doc = SceneDocument & Record<string, unknown>;
type Path = (string | number)[];

/** Every location (path) in a JSON-like tree, found iteratively; the root `[]` is left out. */
export function locations(root: unknown): Path[] {
  const out: Path[] = [];
  const stack: { value: unknown; path: Path }[] = [{ value: root, path: [] }];
  while (stack.length > 0) {
    const { value, path } = stack.pop()!;
    if (path.length > 0) out.push(path);
    if (value === null || typeof value !== 'object') continue;
    if (Array.isArray(value)) value.forEach((v, i) => stack.push({ value: v, path: [...path, i] }));
    else for (const [k, v] of Object.entries(value)) stack.push({ value: v, path: [...path, k] });
  }
  return out;
}

const parentOf = (root: unknown, path: Path): Record<string | number, unknown> =>
  path.slice(0, -1).reduce<unknown>((v, k) => (v as Record<string | number, unknown>)[k], root) as Record<
    string | number,
    unknown
  >;

/** Sets the value at `path` (which must exist up to its last segment). */
export function setAt(root: unknown, path: Path, value: unknown): void {
  parentOf(root, path)[path[path.length - 1]] = value;
}

/** Deletes the field at `path`, or splices the list element out. */
export function deleteAt(root: unknown, path: Path): void {
  const parent = parentOf(root, path);
  const key = path[path.length - 1];
  if (Array.isArray(parent)) parent.splice(key as number, 1);
  else delete parent[key];
}

const numericLocations = (doc: unknown): Path[] =>
  locations(doc).filter((p) => typeof parentOf(doc, p)[p[p.length - 1]] === 'number');

/** Values of every JSON type, for "wrong type" mutations. */
export const ODD_VALUES: readonly unknown[] = [
  null,
  true,
  false,
  0,
  -1,
  1.5,
  '',
  'x',
  'sdf.sphere',
  [],
  [1, 2, 3],
  [1, 2],
  ['a', 'b', 'c'],
  {},
  { x: 1 },
  [[1, 2, 3]],
];
/** Numbers that JSON text can hold but a scene must not (or only just may). */
export const HUGE_NUMBERS: readonly number[] = [
  1e308,
  -1e308,
  1.7976931348623157e308,
  1e6,
  1e6 + 1,
  -1e7,
  1e21,
  2 ** 53 + 2,
  5e-324,
  1e-300,
  -0,
];

function freshId(doc: Doc, prefix: string): string {
  const taken = new Set(doc.nodes.map((n) => n.id));
  let i = doc.nodes.length;
  while (taken.has(`${prefix}${i}`)) i++;
  return `${prefix}${i}`;
}

/** Adds a node of `kind` with default params; returns its id. */
export function addNode(doc: Doc, kind: string): string {
  const id = freshId(doc, kind.split('.')[1]);
  doc.nodes.push({ id, kind, params: defaultParams(CATALOG.get(kind)!), position: { x: 0, y: doc.nodes.length * 60 } });
  return id;
}

const edge = (from: string, to: string, port: string): GraphEdge => ({
  from: { node: from, port: 'out' },
  to: { node: to, port },
});

/** Puts shape node `id` into the scene: the output's input and `id` become the inputs of a new n-ary union. */
export function addToScene(doc: Doc, id: string): void {
  const into = doc.edges.find((e) => e.to.node === doc.output);
  const union = addNode(doc, 'op.unionN');
  if (into) into.to = { node: union, port: 'shapes' };
  doc.edges.push(edge(id, union, 'shapes'), edge(union, doc.output, 'shape'));
}

const kindOf = (n: GraphNode) => CATALOG.get(n.kind)!;
/** Input port names of a node; none when the node or its kind is unknown (earlier mutations may have broken it). */
const portsOf = (n: GraphNode | undefined): string[] => {
  const sig = n ? CATALOG.get(n.kind) : undefined;
  return sig ? inputPorts(sig).map((p) => p.name) : [];
};
const withParams = (doc: Doc, pred: (p: ParamSpec) => boolean) =>
  doc.nodes.flatMap((n) => (CATALOG.get(n.kind)?.params ?? []).filter(pred).map((p) => ({ n, p })));
const fractals = KINDS.filter((k) => k.params.some((p) => p.type === 'int')).map((k) => k.id);

/** One mutation: changes `doc` in place and says what it did. */
export type Mutation = (rng: Rng, doc: Doc) => string;

/** Deletes a random field or list element anywhere. */
export const deleteField: Mutation = (rng, doc) => {
  const path = rng.pick(locations(doc));
  deleteAt(doc, path);
  return `deleted ${path.join('.')}`;
};

/** Replaces a random value by one of another JSON type. */
export const wrongType: Mutation = (rng, doc) => {
  const path = rng.pick(locations(doc));
  const old = JSON.stringify(parentOf(doc, path)[path[path.length - 1]]);
  const value = rng.pick(ODD_VALUES.filter((v) => JSON.stringify(v) !== old));
  setAt(doc, path, structuredClone(value));
  return `set ${path.join('.')} to ${JSON.stringify(value)}`;
};

/** Sets a random number to one of HUGE_NUMBERS. */
export const hugeNumber: Mutation = (rng, doc) => {
  const path = rng.pick(numericLocations(doc));
  const value = rng.pick(HUGE_NUMBERS);
  setAt(doc, path, value);
  return `set ${path.join('.')} to ${value}`;
};

/** Only for objects handed over in code: JSON text cannot hold these. */
export const nonFinite: Mutation = (rng, doc) => {
  const path = rng.pick(numericLocations(doc));
  const value = rng.pick([NaN, Infinity, -Infinity]);
  setAt(doc, path, value);
  return `set ${path.join('.')} to ${value}`;
};

/** Kind ids that do not exist (one, `scene.output`, does, but a second output node is an error). */
export const UNKNOWN_KINDS = [
  'sdf.nope',
  'SDF.SPHERE',
  'sdf.sphere ',
  '',
  'x'.repeat(64),
  'x'.repeat(65),
  'sdf.\u0000',
  'line\nbreak',
  '🦄.unicorn',
  'constructor',
  '__proto__',
  'toString',
  'scene.output',
];

/** Gives a random node one of UNKNOWN_KINDS. */
export const unknownKind: Mutation = (rng, doc) => {
  const node = rng.pick(doc.nodes);
  node.kind = rng.pick(UNKNOWN_KINDS.filter((k) => k !== node.kind));
  return `node ${node.id} kind ${JSON.stringify(node.kind)}`;
};

/** Connects a node to one of its own inputs. */
export const selfEdge: Mutation = (rng, doc) => {
  const node = rng.pick(doc.nodes);
  const ports = portsOf(node);
  doc.edges.push(edge(node.id, node.id, ports.length > 0 ? rng.pick(ports) : 'shape'));
  return `self-edge on ${node.id}`;
};

/** Closes a loop: follows edges forward from an edge's target, then adds an edge from there back to its source. */
export const cycle: Mutation = (rng, doc) => {
  const inner = doc.edges.filter((e) => e.to.node !== doc.output);
  const start = rng.pick(inner.length > 0 ? inner : doc.edges);
  let at = start.to.node;
  for (let steps = rng.int(4); steps > 0; steps--) {
    const next = doc.edges.filter((e) => e.from.node === at && e.to.node !== doc.output);
    if (next.length === 0) break;
    at = rng.pick(next).to.node;
  }
  const ports = portsOf(doc.nodes.find((n) => n.id === start.from.node));
  doc.edges.push(edge(at, start.from.node, ports.length > 0 ? rng.pick(ports) : 'shape'));
  return `cycle back from ${at} to ${start.from.node}`;
};

/** Lists a node twice, or renames one to another's id. */
export const duplicateId: Mutation = (rng, doc) => {
  const a = rng.pick(doc.nodes);
  if (rng.chance(0.5)) {
    doc.nodes.push(structuredClone(a));
    return `node ${a.id} listed twice`;
  }
  const b = rng.pick(doc.nodes.filter((n) => n !== a));
  b.id = a.id;
  return `node id ${a.id} used twice`;
};

/** Lists an edge twice (valid only into the n-ary union's `shapes`). */
export const duplicateEdge: Mutation = (rng, doc) => {
  const e = rng.pick(doc.edges);
  doc.edges.splice(rng.int(doc.edges.length + 1), 0, structuredClone(e));
  return `edge into ${e.to.node}.${e.to.port} listed twice`;
};

const WRONG_SOURCES: Record<ParamSpec['type'], string[]> = {
  float: ['value.vec3', 'value.color'],
  int: ['value.number'],
  bool: ['value.number'],
  enum: ['value.number'],
  vec3: ['value.number', 'value.color'],
  color: ['value.number', 'value.vec3'],
};

/** Drives a param from a node of another type, or drives a param that is no port (int, bool, enum). */
export const paramEdgeWrongType: Mutation = (rng, doc) => {
  let targets = withParams(doc, () => true);
  if (targets.length === 0) {
    addNode(doc, 'sdf.sphere');
    targets = withParams(doc, () => true);
  }
  const { n, p } = rng.pick(targets);
  const shape = rng.chance(0.25)
    ? doc.nodes.find((m) => m.id !== n.id && CATALOG.get(m.kind)?.output === 'sdf')
    : undefined;
  const from = shape?.id ?? addNode(doc, rng.pick(WRONG_SOURCES[p.type]));
  doc.edges.push(edge(from, n.id, p.name));
  return `${from} drives ${n.id}.${p.name} (${p.type})`;
};

const FLOAT_OPS: Record<string, string> = {
  'value.add': 'a',
  'value.multiply': 'b',
  'value.subtract': 'a',
  'value.sin': 'x',
};

/** A valid extension: a chain of value nodes (sometimes from Time) drives a float, vec3 or colour param. */
export const paramEdgeValid: Mutation = (rng, doc) => {
  const free = withParams(doc, (p) => p.type === 'float' || p.type === 'vec3' || p.type === 'color').filter(
    ({ n, p }) => !doc.edges.some((e) => e.to.node === n.id && e.to.port === p.name),
  );
  if (free.length === 0) return 'no drivable param';
  const { n, p } = rng.pick(free);
  let from: string;
  if (p.type === 'float') {
    from = addNode(doc, rng.pick(['value.number', 'value.time']));
    for (let k = rng.int(3); k > 0; k--) {
      const kind = rng.pick(Object.keys(FLOAT_OPS));
      const op = addNode(doc, kind);
      doc.edges.push(edge(from, op, FLOAT_OPS[kind]));
      from = op;
    }
  } else from = addNode(doc, p.type === 'vec3' ? 'value.vec3' : 'value.color');
  doc.edges.push(edge(from, n.id, p.name));
  return `${from} drives ${n.id}.${p.name}`;
};

/** Puts a fractal (a kind with an iteration count) into the scene; returns its node and int param. */
function fractalInScene(rng: Rng, doc: Doc): { node: GraphNode; spec: Extract<ParamSpec, { type: 'int' }> } {
  const id = addNode(doc, rng.pick(fractals));
  addToScene(doc, id);
  const node = doc.nodes.find((m) => m.id === id)!;
  const spec = rng.pick(kindOf(node).params.filter((p) => p.type === 'int')) as Extract<ParamSpec, { type: 'int' }>;
  return { node, spec };
}

/** Gives a fractal in the scene a fractional iteration count. */
export const fractionalInt: Mutation = (rng, doc) => {
  const { node, spec } = fractalInScene(rng, doc);
  node.params[spec.name] = rng.pick([spec.min + 0.5, spec.max - 0.5, spec.min + 1e-9, 0.1]);
  return `${node.id}.${spec.name} = ${node.params[spec.name]}`;
};

/** Iteration counts at (accepted) and past (rejected) their hard caps. */
export const iterationCap: Mutation = (rng, doc) => {
  const { node, spec } = fractalInScene(rng, doc);
  node.params[spec.name] = rng.pick([spec.max, spec.max, spec.max + 1, spec.max * 10, 1e6, 2 ** 31, spec.min - 1]);
  return `${node.id}.${spec.name} = ${node.params[spec.name]} (cap ${spec.max})`;
};

/** Sets a float, vec3 or colour param just outside its range, or the camera fov outside 10..120. */
export const outOfRange: Mutation = (rng, doc) => {
  const numeric = withParams(doc, (p) => p.type === 'float' || p.type === 'vec3' || p.type === 'color');
  if (numeric.length === 0 || rng.chance(0.2)) {
    doc.camera = { eye: [0, 0, 5], target: [0, 0, 0], fov: rng.pick([9.99, 120.01, 0, -45]) };
    return `camera fov ${doc.camera.fov}`;
  }
  const { n, p } = rng.pick(numeric);
  const [lo, hi] =
    p.type === 'color'
      ? [0, 1]
      : p.type === 'vec3'
        ? [p.min ?? -1e6, p.max ?? 1e6]
        : p.type === 'float'
          ? [p.min, p.max]
          : [0, 0];
  const bad = rng.chance(0.5) ? hi + Math.max(1e-6, Math.abs(hi) * 1e-6) : lo - Math.max(1e-6, Math.abs(lo) * 1e-6);
  n.params[p.name] = p.type === 'float' ? bad : [bad, lo, lo];
  return `${n.id}.${p.name} = ${JSON.stringify(n.params[p.name])} (range ${lo}..${hi})`;
};

/** Sets the format version to something this build cannot read, or removes it. */
export const badVersion: Mutation = (rng, doc) => {
  const v = rng.pick<unknown>([0, 2, 1.5, '1', -1, null, 1e308, undefined]);
  if (v === undefined) delete (doc as Record<string, unknown>).version;
  else (doc as Record<string, unknown>).version = v;
  return `version ${JSON.stringify(v)}`;
};

/** Breaks an edge: unknown port or node, reversed, an extra field, or a value into the output. */
export const badEdge: Mutation = (rng, doc) => {
  const e = rng.pick(doc.edges);
  const how = rng.int(6);
  if (how === 0) e.from.port = rng.pick(['shape', 'outx', 'a', 'Out']);
  else if (how === 1)
    e.to.port = rng.pick(
      ['nope', 'out', 'shapes', 'radius', 'x'.repeat(64)].filter(
        (p) => !portsOf(doc.nodes.find((n) => n.id === e.to.node)).includes(p),
      ),
    );
  else if (how === 2) e.to.node = rng.pick(['ghost', 'out2', e.from.node + 'x']);
  else if (how === 3) [e.from, e.to] = [e.to, e.from];
  else if (how === 4) (e as unknown as Record<string, unknown>).weight = 1;
  else doc.edges.push(edge(addNode(doc, 'value.number'), doc.output, 'shape'));
  return `edge mutation ${how} on ${e.from.node} -> ${e.to.node}`;
};

/** The mutations that break a document in one structural way, for the `combined` class. */
export const BREAKING: readonly Mutation[] = [
  deleteField,
  wrongType,
  hugeNumber,
  unknownKind,
  selfEdge,
  cycle,
  duplicateId,
  duplicateEdge,
  paramEdgeWrongType,
  fractionalInt,
  iterationCap,
  outOfRange,
  badEdge,
];
