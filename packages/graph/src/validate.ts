import { checkAnimation } from './animationCheck.js';
import { LIMITS } from './limits.js';
import { documentShellSchema, edgeSchema, nodeSchema, plainEdge, plainNode } from './schema.js';
import { formatPath } from './path.js';
import { unknownRenderOption } from './renderSettings.js';
import { inputPorts, OUTPUT_KIND, type Catalog, type ParamSpec } from './signature.js';
import { topoSort } from './topoSort.js';
import type { Diagnostic, GraphEdge, ParamValue, Result, SceneDocument } from './types.js';

const error = (code: string, path: string, message: string, nodeId?: string): Diagnostic => ({
  severity: 'error',
  code,
  path,
  message,
  ...(nodeId !== undefined ? { nodeId } : {}),
});

/** Quotes text from the file for a message: escaped (no newlines or control characters) and cut to 64 characters. */
const quote = (text: string): string => JSON.stringify(text.length > 64 ? `${text.slice(0, 64)}…` : text);

/** Collects diagnostics up to LIMITS.diagnostics, then one note that more were left out. */
class Report {
  readonly list: Diagnostic[] = [];
  full = false;
  add(d: Diagnostic): void {
    if (this.list.length < LIMITS.diagnostics) this.list.push(d);
    else this.full = true;
  }
  done(): Diagnostic[] {
    if (!this.full) return this.list;
    const note = error(
      'too-many-problems',
      '(document)',
      `Only the first ${LIMITS.diagnostics} problems are listed; fix them and check the file again to see the rest.`,
    );
    return [...this.list, note];
  }
}

/**
 * Checks a document (already JSON-parsed and migrated) against the format schema and the node catalog.
 * Every problem is reported (up to LIMITS.diagnostics), each with its JSON path, node id and a
 * sentence a user understands.
 *
 * @example
 * const r = validateGraph(JSON.parse(text), catalog);
 * if (!r.ok) for (const d of r.errors) console.log(`${d.path}: ${d.message}`);
 */
export function validateGraph(input: unknown, catalog: Catalog): Result<SceneDocument> {
  let doc: SceneDocument;
  try {
    const checked = checkSchema(input);
    if (!checked.ok) return checked;
    doc = checked.value;
  } catch (e) {
    return unreadable(e);
  }
  const errors = [...checkSemantics(doc, catalog), ...checkAnimation(doc, catalog)];
  return errors.length > 0 ? { ok: false, errors } : { ok: true, value: doc, warnings: [] };
}

/**
 * The result for a value that throws while it is read. Only objects built in code get here (a getter or
 * proxy that throws); parsed JSON never does.
 */
export function unreadable(e: unknown): Result<never> {
  const reason = e instanceof Error ? e.message : String(e);
  return {
    ok: false,
    errors: [
      error('unreadable', '(document)', `The document could not be read: reading it failed with ${quote(reason)}.`),
    ],
  };
}

type Issue = { code: string; message: string; path: PropertyKey[]; keys?: string[]; issues?: { message: string }[] };

/** The schema part: the document's own fields, then node and edge elements one at a time until the report is full. */
function checkSchema(input: unknown): Result<SceneDocument> {
  const report = new Report();
  const addIssues = (issues: readonly Issue[], prefix: PropertyKey[]) => {
    for (const issue of issues) {
      if (
        issue.code === 'unrecognized_keys' &&
        issue.keys &&
        prefix.length === 0 &&
        issue.path.length === 1 &&
        issue.path[0] === 'render'
      ) {
        // One diagnostic per unknown option, at its own path, so each names its key.
        for (const key of issue.keys)
          if (!report.full)
            report.add(error('unknown-render-option', formatPath(['render', key]), unknownRenderOption(key)));
      } else report.add(schemaDiagnostic(input, issue, prefix));
    }
  };
  const shell = documentShellSchema.safeParse(input);
  if (!shell.success) addIssues(shell.error.issues as Issue[], []);
  const obj = input !== null && typeof input === 'object' ? (input as { nodes?: unknown; edges?: unknown }) : {};
  const checkList = <T>(key: 'nodes' | 'edges', schema: typeof nodeSchema | typeof edgeSchema, limit: number): T[] => {
    const list = obj[key];
    const out: T[] = [];
    // A list over its limit is refused as a whole (the shell said so) without reading its elements.
    if (!Array.isArray(list) || list.length > limit) return out;
    const plain = key === 'nodes' ? plainNode : plainEdge;
    for (let i = 0; i < list.length && !report.full; i++) {
      const fast = plain(list[i]);
      if (fast) {
        out.push(fast as T);
        continue;
      }
      const r = schema.safeParse(list[i]);
      if (r.success) out.push(r.data as T);
      else addIssues(r.error.issues as Issue[], [key, i]);
    }
    return out;
  };
  const nodes = checkList<SceneDocument['nodes'][number]>('nodes', nodeSchema, LIMITS.nodes);
  const edges = checkList<GraphEdge>('edges', edgeSchema, LIMITS.edges);
  if (!shell.success || report.list.length > 0) return { ok: false, errors: report.done() };
  return { ok: true, value: { ...shell.data, nodes, edges } as SceneDocument, warnings: [] };
}

function schemaDiagnostic(input: unknown, issue: Issue, prefix: PropertyKey[]): Diagnostic {
  const path = [...prefix, ...issue.path];
  let text: string;
  if (issue.code === 'invalid_key') {
    // Point at the object holding the bad key: the key itself may be any text, even empty.
    const key = String(path.pop());
    text = `has an invalid param name ${quote(key)}: a name ${issue.issues?.[0]?.message ?? 'starts with a lowercase letter'}`;
  } else text = describeIssue(issue);
  const where = formatPath(path);
  const nodeId = nodeIdAt(input, path);
  const node = nodeId !== undefined ? `Node ${quote(nodeId)}: ` : '';
  return error('schema', where, `${node}${where} ${text}.`, nodeId);
}

/** What zod calls a type, as a user reads it. */
const TYPE_WORDS: Record<string, string> = {
  object: 'an object',
  record: 'an object',
  array: 'a list',
  tuple: 'a list',
  string: 'a string',
  number: 'a number',
  int: 'a whole number',
  boolean: 'true or false',
};

function describeIssue(issue: Issue): string {
  if (issue.code === 'unrecognized_keys' && issue.keys) {
    const keys = issue.keys.slice(0, 5).map(quote).join(', ');
    const more = issue.keys.length > 5 ? ` and ${issue.keys.length - 5} more` : '';
    return `has unknown field${issue.keys.length > 1 ? 's' : ''} ${keys}${more}`;
  }
  const typed = /expected (\w+), received (\w+)/.exec(issue.message);
  if (typed) {
    const expected = TYPE_WORDS[typed[1]] ?? `a ${typed[1]}`;
    return typed[2] === 'undefined' ? `is missing (expected ${expected})` : `must be ${expected} (found ${typed[2]})`;
  }
  // zod's own wording ("Invalid input", "Too big: ...") means a check lacks a message in schema.ts.
  if (/^(Invalid|Too (big|small))/.test(issue.message)) return 'has a value that is not allowed here';
  return issue.message;
}

function nodeIdAt(input: unknown, path: readonly PropertyKey[]): string | undefined {
  if (path[0] !== 'nodes' || typeof path[1] !== 'number') return undefined;
  const nodes = (input as { nodes?: unknown[] }).nodes;
  const node = Array.isArray(nodes) ? nodes[path[1]] : undefined;
  const id = node && typeof node === 'object' ? (node as { id?: unknown }).id : undefined;
  return typeof id === 'string' ? id.slice(0, 64) : undefined;
}

function checkSemantics(doc: SceneDocument, catalog: Catalog): Diagnostic[] {
  const report = new Report();
  const index = new Map<string, number>();
  doc.nodes.forEach((node, i) => {
    if (index.has(node.id))
      report.add(
        error('duplicate-id', `nodes[${i}].id`, `Node id "${node.id}" is used by more than one node.`, node.id),
      );
    else index.set(node.id, i);
    const sig = catalog.get(node.kind);
    if (!sig) {
      report.add(
        error('unknown-kind', `nodes[${i}].kind`, `Node "${node.id}" has unknown kind ${quote(node.kind)}.`, node.id),
      );
      return;
    }
    const specs = new Map(sig.params.map((p) => [p.name, p]));
    for (const [name, value] of Object.entries(node.params)) {
      const spec = specs.get(name);
      const path = `nodes[${i}].params.${name}`;
      if (!spec)
        report.add(error('unknown-param', path, `Node "${node.id}" (${sig.title}) has no param "${name}".`, node.id));
      else {
        const problem = checkParam(spec, value);
        if (problem)
          report.add(
            error('bad-param', path, `Node "${node.id}" (${sig.title}): param "${name}" ${problem}.`, node.id),
          );
      }
    }
    for (const spec of sig.params) {
      if (!(spec.name in node.params))
        report.add(
          error(
            'missing-param',
            `nodes[${i}].params`,
            `Node "${node.id}" (${sig.title}) is missing param "${spec.name}".`,
            node.id,
          ),
        );
    }
  });

  const outputIndex = index.get(doc.output);
  if (outputIndex === undefined)
    report.add(error('no-output', 'output', `The output node "${doc.output}" does not exist.`));
  else if (doc.nodes[outputIndex].kind !== OUTPUT_KIND)
    report.add(
      error('bad-output', 'output', `The output node "${doc.output}" must be a Scene Output node.`, doc.output),
    );
  const outputs = doc.nodes.filter((n) => n.kind === OUTPUT_KIND);
  if (outputs.length > 1)
    report.add(error('many-outputs', 'nodes', `A scene has exactly one Scene Output node; found ${outputs.length}.`));

  const taken = new Map<string, number>();
  doc.edges.forEach((edge, i) => {
    const path = `edges[${i}]`;
    const fromNode = index.has(edge.from.node) ? doc.nodes[index.get(edge.from.node)!] : undefined;
    const toNode = index.has(edge.to.node) ? doc.nodes[index.get(edge.to.node)!] : undefined;
    if (!fromNode)
      report.add(
        error(
          'dangling-edge',
          `${path}.from.node`,
          `Edge ${i} starts at node "${edge.from.node}", which does not exist.`,
        ),
      );
    if (!toNode)
      report.add(
        error('dangling-edge', `${path}.to.node`, `Edge ${i} ends at node "${edge.to.node}", which does not exist.`),
      );
    if (!fromNode || !toNode) return;
    if (edge.from.node === edge.to.node) {
      report.add(error('self-edge', path, `Edge ${i} connects node "${edge.from.node}" to itself.`, edge.to.node));
      return;
    }
    const fromSig = catalog.get(fromNode.kind);
    const toSig = catalog.get(toNode.kind);
    if (!fromSig || !toSig) return;
    if (edge.from.port !== 'out' || fromSig.output === null) {
      report.add(
        error(
          'bad-port',
          `${path}.from.port`,
          `Node "${fromNode.id}" (${fromSig.title}) has no output port "${edge.from.port}".`,
          fromNode.id,
        ),
      );
      return;
    }
    const port = inputPorts(toSig).find((p) => p.name === edge.to.port);
    if (!port) {
      report.add(
        error(
          'bad-port',
          `${path}.to.port`,
          `Node "${toNode.id}" (${toSig.title}) has no input port "${edge.to.port}".`,
          toNode.id,
        ),
      );
      return;
    }
    if (port.type !== fromSig.output) {
      report.add(
        error(
          'type-mismatch',
          path,
          `Cannot connect ${fromSig.title} "${fromNode.id}" (${fromSig.output}) to input "${port.name}" of ${toSig.title} "${toNode.id}" (${port.type}).`,
          toNode.id,
        ),
      );
    }
    const key = `${edge.to.node}\u0000${edge.to.port}`;
    if (!port.variadic && taken.has(key)) {
      report.add(
        error(
          'multiple-edges',
          path,
          `Input "${port.name}" of node "${toNode.id}" already has a connection (edge ${taken.get(key)}); an input takes one edge.`,
          toNode.id,
        ),
      );
    } else taken.set(key, i);
  });

  const links = doc.edges.filter((e) => e.from.node !== e.to.node);
  const { order, cyclic } = topoSort(
    doc.nodes.map((n) => n.id).filter((id, i) => index.get(id) === i),
    links,
  );
  if (cyclic.length > 0) {
    const shown = cyclic
      .slice(0, 8)
      .map((id) => `"${id}"`)
      .join(', ');
    report.add(
      error(
        'cycle',
        'edges',
        `The graph has a cycle through ${shown}${cyclic.length > 8 ? ', ...' : ''}; edges must not loop back.`,
        cyclic[0],
      ),
    );
  } else {
    const deep = deepestChain(order, links);
    if (deep.length > LIMITS.depth) {
      report.add(
        error(
          'too-deep',
          `nodes[${index.get(deep.end)}]`,
          `The graph is too deep: node "${deep.end}" ends a chain of ${deep.length} connected nodes, and at most ${LIMITS.depth} are allowed.`,
          deep.end,
        ),
      );
    }
  }
  return report.done();
}

/** The longest chain of edges (counted in nodes) in an acyclic graph given in topological order, and the node it ends at. */
function deepestChain(order: readonly string[], edges: readonly GraphEdge[]): { end: string; length: number } {
  const depth = new Map<string, number>(order.map((id) => [id, 1]));
  const next = new Map<string, string[]>();
  for (const e of edges) {
    if (!depth.has(e.from.node) || !depth.has(e.to.node)) continue;
    const list = next.get(e.from.node);
    if (list) list.push(e.to.node);
    else next.set(e.from.node, [e.to.node]);
  }
  let deepest = { end: order[0] ?? '', length: order.length > 0 ? 1 : 0 };
  for (const id of order) {
    const d = depth.get(id)!;
    if (d > deepest.length) deepest = { end: id, length: d };
    for (const to of next.get(id) ?? []) if (depth.get(to)! < d + 1) depth.set(to, d + 1);
  }
  return deepest;
}

/** Returns why `value` is not acceptable for `spec`, or null when it is. */
export function checkParam(spec: ParamSpec, value: ParamValue): string | null {
  switch (spec.type) {
    case 'float':
    case 'int':
      if (typeof value !== 'number') return `must be a number`;
      if (spec.type === 'int' && !Number.isInteger(value)) return `must be a whole number`;
      if (value < spec.min || value > spec.max) return `must be between ${spec.min} and ${spec.max} (got ${value})`;
      return null;
    case 'bool':
      return typeof value === 'boolean' ? null : 'must be true or false';
    case 'enum':
      return typeof value === 'string' && spec.options.includes(value)
        ? null
        : `must be one of ${spec.options.map((o) => `"${o}"`).join(', ')}`;
    case 'vec3':
    case 'color': {
      if (!Array.isArray(value) || value.length !== 3) return 'must be a list of three numbers';
      const [lo, hi] = spec.type === 'color' ? [0, 1] : [spec.min ?? -Infinity, spec.max ?? Infinity];
      if (value.some((c) => c < lo || c > hi)) return `must have every component between ${lo} and ${hi}`;
      return null;
    }
  }
}
