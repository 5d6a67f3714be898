import { LIMITS } from './limits.js';
import { formatPath } from './path.js';
import { error, quote, Report } from './report.js';
import { unknownRenderOption } from './renderSettings.js';
import { documentShellSchema, edgeSchema, nodeSchema, plainEdge, plainNode } from './schema.js';
import type { Definition } from './definitions/types.js';
import type { Diagnostic, GraphEdge, GraphNode, Result, SceneDocument } from './types.js';

type Issue = { code: string; message: string; path: PropertyKey[]; keys?: string[]; issues?: { message: string }[] };

/** The schema part: the document's own fields, then node and edge elements one at a time until the report is full. */
export function checkSchema(input: unknown): Result<SceneDocument> {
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
  const obj = input !== null && typeof input === 'object' ? (input as Record<string, unknown>) : {};
  const defs = graphsOf(obj.definitions);
  const total = (key: 'nodes' | 'edges') =>
    defs.reduce(
      (n, d) => n + (d && Array.isArray(d[key]) ? d[key].length : 0),
      Array.isArray(obj[key]) ? obj[key].length : 0,
    );
  // The limits hold for all graphs together; each list alone over its limit is the shell's to report.
  let tooMany = false;
  for (const [key, limit] of [
    ['nodes', LIMITS.nodes],
    ['edges', LIMITS.edges],
  ] as const) {
    const count = total(key);
    if (count > limit && defs.length > 0) {
      tooMany = true;
      const message = `The scene and its definitions hold ${count} ${key} together; at most ${limit} are allowed.`;
      report.add(error('too-large', 'definitions', message));
    }
  }
  if (tooMany) return { ok: false, errors: report.done() };
  const checkList = <T>(
    holder: Record<string, unknown>,
    key: 'nodes' | 'edges',
    limit: number,
    prefix: PropertyKey[],
  ): T[] => {
    const list = holder[key];
    const out: T[] = [];
    // A list over its limit is refused as a whole (the shell said so) without reading its elements.
    if (!Array.isArray(list) || list.length > limit) return out;
    const plain = key === 'nodes' ? plainNode : plainEdge;
    const schema = key === 'nodes' ? nodeSchema : edgeSchema;
    for (let i = 0; i < list.length && !report.full; i++) {
      const fast = plain(list[i]);
      if (fast) {
        out.push(fast as T);
        continue;
      }
      const r = schema.safeParse(list[i]);
      if (r.success) out.push(r.data as T);
      else addIssues(r.error.issues as Issue[], [...prefix, key, i]);
    }
    return out;
  };
  const nodes = checkList<GraphNode>(obj, 'nodes', LIMITS.nodes, []);
  const edges = checkList<GraphEdge>(obj, 'edges', LIMITS.edges, []);
  const graphs = defs.map((graph, i) => {
    if (!graph) return undefined;
    const prefix = ['definitions', i, 'graph'];
    return {
      nodes: checkList<GraphNode>(graph, 'nodes', LIMITS.nodes, prefix),
      edges: checkList<GraphEdge>(graph, 'edges', LIMITS.edges, prefix),
    };
  });
  if (!shell.success || report.list.length > 0) return { ok: false, errors: report.done() };
  const value = { ...shell.data, nodes, edges } as SceneDocument;
  if (shell.data.definitions)
    value.definitions = shell.data.definitions.map((d, i) => {
      const checked = graphs[i];
      return (d.graph && checked ? { ...d, graph: { ...d.graph, ...checked } } : d) as Definition;
    });
  return { ok: true, value, warnings: [] };
}

/** The `graph` object of each definition in a list that is not yet checked (undefined where there is none). */
function graphsOf(list: unknown): (Record<string, unknown> | undefined)[] {
  if (!Array.isArray(list) || list.length > LIMITS.definitions) return [];
  return list.map((d) => {
    const graph = d !== null && typeof d === 'object' ? (d as { graph?: unknown }).graph : undefined;
    return graph !== null && typeof graph === 'object' && !Array.isArray(graph)
      ? (graph as Record<string, unknown>)
      : undefined;
  });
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
  const { nodeId, definition } = ownerAt(input, path);
  const node = nodeId !== undefined ? `Node ${quote(nodeId)}: ` : '';
  return error('schema', where, `${node}${where} ${text}.`, nodeId, definition);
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

/** The node (and definition) a schema issue belongs to, from the raw input: ids are read, not trusted. */
function ownerAt(input: unknown, path: readonly PropertyKey[]): { nodeId?: string; definition?: string } {
  const idOf = (v: unknown): string | undefined => {
    const id = v !== null && typeof v === 'object' ? (v as { id?: unknown }).id : undefined;
    return typeof id === 'string' ? id.slice(0, 64) : undefined;
  };
  const at = (list: unknown, i: PropertyKey): unknown =>
    Array.isArray(list) && typeof i === 'number' ? list[i] : undefined;
  const root = input as { nodes?: unknown; definitions?: unknown };
  if (path[0] === 'nodes') return { nodeId: idOf(at(root.nodes, path[1])) };
  if (path[0] !== 'definitions') return {};
  const def = at(root.definitions, path[1]) as { graph?: { nodes?: unknown } } | undefined;
  const definition = idOf(def);
  if (path[2] !== 'graph' || path[3] !== 'nodes') return { definition };
  return { definition, nodeId: idOf(at(def?.graph?.nodes, path[4])) };
}
