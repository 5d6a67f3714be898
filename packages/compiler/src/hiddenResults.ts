import { OUTPUT_PORT, tryExpandInstances, type SceneDocument, type Vec3 } from '@sdfgraph/graph';
import { compileProgram } from './compile.js';
import { packBounds } from './plan/pack.js';
import { getKind } from './kinds/registry.js';
import type { Sphere } from './kinds/types.js';
import { evaluateIr } from './eval/cpu.js';
import { envFrom } from './plan/env.js';
import { shapeBound, shapeLipschitz } from './plan/shapeInfo.js';

/** Why a scene, or one combinator in it, draws nothing new. */
export type HiddenResultKind = 'empty' | 'inside' | 'removesAll' | 'hiddenCut' | 'disjoint';

/** One finding of findHiddenResults: the node it is about and a sentence for the viewport. */
export interface HiddenResult {
  kind: HiddenResultKind;
  /** The combinator (or, for `empty`, the node feeding the output). */
  node: string;
  message: string;
}

/** Limits of findHiddenResults; the defaults keep one check of a small scene well under 100 ms. */
export interface HiddenResultOptions {
  /** Scenes with more nodes are not checked (the check compiles each operand). */
  maxNodes?: number;
  /** Distance evaluations one proof may spend before it gives up (and reports nothing). */
  maxSamples?: number;
}

/** A shape's distance (divided by its Lipschitz bound, so it never overstates) and bounding sphere. */
interface Field {
  distance(p: Vec3): number;
  bound: Sphere | null;
  empty: boolean;
}

/** One cell test: true when the cell (centre p, enclosing radius r) is settled, false to split it, 'found' to stop. */
type CellTest = (p: Vec3, r: number) => boolean | 'found';

const BASE_CELLS = 6;
const MAX_DEPTH = 4;

/**
 * Finds what makes a scene draw nothing new: an output with no volume at all, and binary
 * combinators whose result equals one operand (a union operand inside the other, a subtraction that
 * removes everything, cuts only inside, or misses; an intersection of shapes that never meet).
 * Every finding is proved on the CPU evaluator over an octree of the operands' bounding spheres
 * (a cell is settled when a distance at its centre exceeds its radius, as sphere tracing argues:
 * Hart, "Sphere tracing", 1996); what cannot be proved within the budget is not reported.
 *
 * @example
 * for (const f of findHiddenResults(doc)) console.log(f.message);
 */
export function findHiddenResults(doc: SceneDocument, options: HiddenResultOptions = {}): HiddenResult[] {
  // Combinators inside instances are checked in the expanded twin (where each instance has its own
  // values), and a finding there belongs to the instance it was copied from. GLSL definitions cannot be
  // expanded: their instances are then opaque shapes, checked as operands only.
  if (doc.definitions?.length) {
    const twin = tryExpandInstances(doc);
    if (twin.ok) return findHiddenResults(twin.doc, options).map((f) => ownedFinding(doc, f));
  }
  if (doc.nodes.length > (options.maxNodes ?? 40)) return [];
  const budget = options.maxSamples ?? 30_000;
  const root = doc.edges.find((e) => e.to.node === doc.output);
  if (!root) return [];
  const found: HiddenResult[] = [];
  const whole = fieldOf(doc, root.from.node);
  if (!whole) return [];
  if (whole.empty || proveEmpty(whole, budget)) {
    found.push({
      kind: 'empty',
      node: root.from.node,
      message:
        'Nothing is drawn: the shape connected to the output is empty everywhere (for example an intersection of ' +
        'shapes that do not meet, or a subtraction that removes everything).',
    });
  }
  for (const id of reachable(doc, doc.output)) {
    const node = doc.nodes.find((n) => n.id === id)!;
    const role = roleOf(node.kind);
    if (!role) continue;
    const ea = doc.edges.find((e) => e.to.node === id && e.to.port === 'a');
    const eb = doc.edges.find((e) => e.to.node === id && e.to.port === 'b');
    if (!ea || !eb) continue;
    const a = fieldOf(doc, ea.from.node);
    const b = fieldOf(doc, eb.from.node);
    if (!a || !b || a.empty || b.empty) continue;
    const name = (n: string) => `"${labelOf(doc, n)}"`;
    const [na, nb, nn] = [name(ea.from.node), name(eb.from.node), name(id)];
    const push = (kind: HiddenResultKind, message: string) => found.push({ kind, node: id, message });
    if (role === 'union') {
      if (proveInside(a, b, budget))
        push('inside', `${nn}: ${na} lies entirely inside ${nb}, so it adds nothing to the union.`);
      else if (proveInside(b, a, budget))
        push('inside', `${nn}: ${nb} lies entirely inside ${na}, so it adds nothing to the union.`);
    } else if (role === 'subtraction') {
      if (proveInside(a, b, budget))
        push('removesAll', `${nn}: ${na} lies entirely inside ${nb}, so subtracting ${nb} removes all of it.`);
      else if (proveInside(b, a, budget))
        push(
          'hiddenCut',
          `${nn}: ${nb} lies entirely inside ${na}, so the cut is a hidden hollow and the outside looks unchanged.`,
        );
      else if (proveDisjoint(a, b, budget))
        push('disjoint', `${nn}: ${nb} does not touch ${na}, so nothing is cut away.`);
    } else if (proveDisjoint(a, b, budget)) {
      push('disjoint', `${nn}: ${na} and ${nb} do not meet, so their intersection is empty.`);
    }
  }
  return found;
}

/**
 * A finding of the expanded twin, told of the scene's node: copies are named `<instance>_<inner id>`
 * (expandInstances), so a node missing from the scene belongs to the longest instance id it starts with.
 */
function ownedFinding(doc: SceneDocument, f: HiddenResult): HiddenResult {
  if (doc.nodes.some((n) => n.id === f.node)) return f;
  const owner = doc.nodes
    .filter((n) => f.node.startsWith(`${n.id}_`))
    .reduce<string | null>((best, n) => (best && best.length >= n.id.length ? best : n.id), null);
  if (owner === null) return f;
  return { ...f, node: owner, message: `Inside "${labelOf(doc, owner)}": ${f.message}` };
}

type Role = 'union' | 'subtraction' | 'intersection';

/** The binary combinators by what they do (smooth, chamfer and round variants included). */
function roleOf(kind: string): Role | null {
  const def = getKind(kind);
  if (!def || def.category !== 'combine' || kind === 'op.unionN') return null;
  if (/union/i.test(kind)) return 'union';
  if (/subtraction/i.test(kind)) return 'subtraction';
  if (/intersection/i.test(kind)) return 'intersection';
  return null;
}

function labelOf(doc: SceneDocument, id: string): string {
  const n = doc.nodes.find((x) => x.id === id);
  const instanceOf = doc.definitions?.find((d) => `def.${d.id}` === n?.kind);
  return n?.label || getKind(n?.kind ?? '')?.title || instanceOf?.name || id;
}

/** Nodes the output depends on (walking edges backwards from it). */
function reachable(doc: SceneDocument, from: string): string[] {
  const seen = new Set<string>([from]);
  const todo = [from];
  while (todo.length > 0) {
    const id = todo.pop()!;
    for (const e of doc.edges)
      if (e.to.node === id && !seen.has(e.from.node)) {
        seen.add(e.from.node);
        todo.push(e.from.node);
      }
  }
  seen.delete(from);
  return [...seen];
}

/** The field of the shape node `id` puts out, compiled as if it were connected to the output. */
function fieldOf(doc: SceneDocument, id: string): Field | null {
  const sub: SceneDocument = {
    ...doc,
    edges: [
      ...doc.edges.filter((e) => e.to.node !== doc.output),
      { from: { node: id, port: OUTPUT_PORT }, to: { node: doc.output, port: 'shape' } },
    ],
  };
  const program = compileProgram(sub, { target: 'snippet' });
  if (!program.result.ok) return null;
  const env = envFrom(sub, 0);
  const root = program.ir.root;
  const bound = shapeBound(root, env);
  const bounds = packBounds(program.culling, env);
  const lipschitz = Math.max(1, shapeLipschitz(root, env));
  const distance = (p: Vec3) => {
    env.memo.clear();
    return evaluateIr(root, program.culling, bounds, env, p).d / lipschitz;
  };
  return { distance, bound: bound && bound.radius >= 0 ? bound : null, empty: bound !== null && bound.radius < 0 };
}

/** No point of `f` is inside. */
function proveEmpty(f: Field, budget: number): boolean {
  if (!f.bound) return false;
  return proveCells(f.bound, budget, (p, r) => {
    const d = f.distance(p);
    return d <= 0 ? 'found' : d > r;
  });
}

/** Every point inside `a` is inside `b`. */
function proveInside(a: Field, b: Field, budget: number): boolean {
  if (!a.bound || !b.bound) return false;
  return proveCells(a.bound, budget, (p, r) => {
    const da = a.distance(p);
    const db = b.distance(p);
    if (da < 0 && db > 0) return 'found';
    return da > r || db < -r;
  });
}

/** No point is inside both. */
function proveDisjoint(a: Field, b: Field, budget: number): boolean {
  if (!a.bound) return false;
  return proveCells(a.bound, budget, (p, r) => {
    const da = a.distance(p);
    const db = b.distance(p);
    if (da < 0 && db < 0) return 'found';
    return da > r || db > r;
  });
}

/**
 * True when `test` settles every cell of an octree over the cube around `bound` (splitting unsettled
 * cells down to MAX_DEPTH); false when a cell says 'found', stays unsettled, or the budget runs out.
 * Points outside the bounding sphere are outside the shape, so the cube covers every inside point.
 */
function proveCells(bound: Sphere, budget: number, test: CellTest): boolean {
  let left = budget;
  const size = (2 * bound.radius) / BASE_CELLS;
  const cells: { p: Vec3; size: number; depth: number }[] = [];
  for (let i = 0; i < BASE_CELLS; i++)
    for (let j = 0; j < BASE_CELLS; j++)
      for (let k = 0; k < BASE_CELLS; k++) {
        const at = (c: number, n: number) => c - bound.radius + (n + 0.5) * size;
        cells.push({ p: [at(bound.center[0], i), at(bound.center[1], j), at(bound.center[2], k)], size, depth: 0 });
      }
  // Breadth first: a witness that ends the proof usually shows at the coarse levels already.
  for (let next = 0; next < cells.length; next++) {
    const cell = cells[next];
    if (--left < 0) return false;
    const r = (cell.size * Math.sqrt(3)) / 2;
    const t = test(cell.p, r);
    if (t === 'found') return false;
    if (t) continue;
    if (cell.depth >= MAX_DEPTH) return false;
    const h = cell.size / 4;
    for (const dx of [-h, h])
      for (const dy of [-h, h])
        for (const dz of [-h, h])
          cells.push({
            p: [cell.p[0] + dx, cell.p[1] + dy, cell.p[2] + dz],
            size: cell.size / 2,
            depth: cell.depth + 1,
          });
  }
  return true;
}
