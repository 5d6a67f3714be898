import { LIMITS } from './limits.js';
import { error, quote, type Report } from './report.js';
import { inputPorts, nodeOutputType, OUTPUT_KIND, type Catalog } from './signature.js';
import { topoSort } from './topoSort.js';
import { DEFINITION_OUTPUT_KIND, definitionIdOf, PARAM_KIND, SHAPE_KIND } from './definitions/types.js';
import { checkParam } from './checkParam.js';
import type { GraphEdge, GraphNode } from './types.js';

/** Nodes, edges and the id of the output node: the scene's graph or one definition's. */
export interface GraphBody {
  nodes: readonly GraphNode[];
  edges: readonly GraphEdge[];
  output: string;
}

/** Where a graph sits in the document, so diagnostics carry the right paths and words. */
export interface GraphScope {
  /** Prefix of every path: '' for the scene, `definitions[2].graph.` inside a definition. */
  prefix: string;
  /** The definition id, for graphs inside one. */
  definition?: string;
  /** Whether the definition declares params and shapes (so a missing `def.param` kind can be explained). */
  declares?: { params: boolean; shapes: boolean };
  /** Nodes one instance stands for in a chain (a definition's own depth), by kind; other kinds count 1. */
  depthOf?: ReadonlyMap<string, number>;
}

/** What a checked graph measures, for the definitions' expansion limits. */
export interface GraphMeasure {
  /** The longest chain of connected nodes, counting the chains inside instances. */
  depth: number;
}

/**
 * Checks one graph's nodes, params, edges, output and cycles against `catalog`, adding diagnostics to
 * `report`. The scene and every definition graph go through here, so both get the same rules and messages;
 * inside a definition each message starts with `Definition "<id>": ` and each path with `scope.prefix`.
 */
export function checkGraph(graph: GraphBody, catalog: Catalog, report: Report, scope: GraphScope): GraphMeasure {
  const { prefix, definition } = scope;
  const lead = definition !== undefined ? `Definition ${quote(definition)}: ` : '';
  const add = (code: string, path: string, message: string, nodeId?: string) =>
    report.add(error(code, prefix + path, lead + message, nodeId, definition));
  const index = new Map<string, number>();
  graph.nodes.forEach((node, i) => {
    if (index.has(node.id))
      add('duplicate-id', `nodes[${i}].id`, `Node id "${node.id}" is used by more than one node.`, node.id);
    else index.set(node.id, i);
    const sig = catalog.get(node.kind);
    if (!sig) {
      const [code, message] = unknownKind(node, scope);
      add(code, `nodes[${i}].kind`, message, node.id);
      return;
    }
    const specs = new Map(sig.params.map((p) => [p.name, p]));
    for (const [name, value] of Object.entries(node.params)) {
      const spec = specs.get(name);
      const path = `nodes[${i}].params.${name}`;
      if (!spec) add('unknown-param', path, `Node "${node.id}" (${sig.title}) has no param "${name}".`, node.id);
      else {
        const problem = checkParam(spec, value);
        if (problem) add('bad-param', path, `Node "${node.id}" (${sig.title}): param "${name}" ${problem}.`, node.id);
      }
    }
    for (const spec of sig.params) {
      if (!(spec.name in graph.nodes[i].params))
        add(
          'missing-param',
          `nodes[${i}].params`,
          `Node "${node.id}" (${sig.title}) is missing param "${spec.name}".`,
          node.id,
        );
    }
  });
  checkOutput(graph, index, scope, add);
  checkEdges(graph, catalog, index, add);

  const links = graph.edges.filter((e) => e.from.node !== e.to.node);
  const ids = graph.nodes.map((n) => n.id).filter((id, i) => index.get(id) === i);
  const { order, cyclic } = topoSort(ids, links);
  if (cyclic.length > 0) {
    const shown = cyclic
      .slice(0, 8)
      .map((id) => `"${id}"`)
      .join(', ');
    add(
      'cycle',
      'edges',
      `The graph has a cycle through ${shown}${cyclic.length > 8 ? ', ...' : ''}; edges must not loop back.`,
      cyclic[0],
    );
    return { depth: 0 };
  }
  const weight = (id: string) => scope.depthOf?.get(graph.nodes[index.get(id)!].kind) ?? 1;
  const deep = deepestChain(order, links, weight);
  if (deep.length > LIMITS.depth) {
    const inner = deep.throughInstance ? ' (counting the nodes inside instances)' : '';
    add(
      'too-deep',
      `nodes[${index.get(deep.end)}]`,
      `The graph is too deep: node "${deep.end}" ends a chain of ${deep.length} connected nodes${inner}, and at most ${LIMITS.depth} are allowed.`,
      deep.end,
    );
  }
  return { depth: deep.length };
}

/** The code and message for a node whose kind the catalog lacks, naming the definition-specific reasons. */
function unknownKind(node: GraphNode, scope: GraphScope): [string, string] {
  const inside = scope.definition !== undefined;
  const defId = definitionIdOf(node.kind);
  if (defId !== null)
    return [
      'unknown-definition',
      `Node "${node.id}" is an instance of definition ${quote(defId)}, which this document does not define.`,
    ];
  const inner = node.kind === PARAM_KIND || node.kind === SHAPE_KIND || node.kind === DEFINITION_OUTPUT_KIND;
  if (inner && !inside)
    return [
      'unknown-kind',
      `Node "${node.id}" has kind "${node.kind}", which exists only inside a definition's graph.`,
    ];
  if (node.kind === PARAM_KIND && !scope.declares?.params)
    return ['unknown-kind', `Node "${node.id}" is a Param node, but the definition declares no params.`];
  if (node.kind === SHAPE_KIND && !scope.declares?.shapes)
    return ['unknown-kind', `Node "${node.id}" is a Shape Input node, but the definition declares no shapes.`];
  if (node.kind === OUTPUT_KIND && inside)
    return [
      'unknown-kind',
      `Node "${node.id}" is a Scene Output node, which a definition's graph cannot hold (it ends in a Definition Output node).`,
    ];
  return ['unknown-kind', `Node "${node.id}" has unknown kind ${quote(node.kind)}.`];
}

type Add = (code: string, path: string, message: string, nodeId?: string) => void;

function checkOutput(graph: GraphBody, index: ReadonlyMap<string, number>, scope: GraphScope, add: Add): void {
  const inside = scope.definition !== undefined;
  const kind = inside ? DEFINITION_OUTPUT_KIND : OUTPUT_KIND;
  const title = inside ? 'Definition Output' : 'Scene Output';
  const outputIndex = index.get(graph.output);
  if (outputIndex === undefined) add('no-output', 'output', `The output node "${graph.output}" does not exist.`);
  else if (graph.nodes[outputIndex].kind !== kind)
    add('bad-output', 'output', `The output node "${graph.output}" must be a ${title} node.`, graph.output);
  const outputs = graph.nodes.filter((n) => n.kind === kind).length;
  if (outputs > 1)
    add(
      'many-outputs',
      'nodes',
      `A ${inside ? 'definition' : 'scene'} has exactly one ${title} node; found ${outputs}.`,
    );
}

function checkEdges(graph: GraphBody, catalog: Catalog, index: ReadonlyMap<string, number>, add: Add): void {
  const taken = new Map<string, number>();
  graph.edges.forEach((edge, i) => {
    const path = `edges[${i}]`;
    const fromNode = index.has(edge.from.node) ? graph.nodes[index.get(edge.from.node)!] : undefined;
    const toNode = index.has(edge.to.node) ? graph.nodes[index.get(edge.to.node)!] : undefined;
    if (!fromNode)
      add('dangling-edge', `${path}.from.node`, `Edge ${i} starts at node "${edge.from.node}", which does not exist.`);
    if (!toNode)
      add('dangling-edge', `${path}.to.node`, `Edge ${i} ends at node "${edge.to.node}", which does not exist.`);
    if (!fromNode || !toNode) return;
    if (edge.from.node === edge.to.node) {
      add('self-edge', path, `Edge ${i} connects node "${edge.from.node}" to itself.`, edge.to.node);
      return;
    }
    const fromSig = catalog.get(fromNode.kind);
    const toSig = catalog.get(toNode.kind);
    if (!fromSig || !toSig) return;
    const fromType = nodeOutputType(fromSig, fromNode.params);
    if (edge.from.port !== 'out' || fromType === null) {
      const message = `Node "${fromNode.id}" (${fromSig.title}) has no output port "${edge.from.port}".`;
      add('bad-port', `${path}.from.port`, message, fromNode.id);
      return;
    }
    const port = inputPorts(toSig).find((p) => p.name === edge.to.port);
    if (!port) {
      const message = `Node "${toNode.id}" (${toSig.title}) has no input port "${edge.to.port}".`;
      add('bad-port', `${path}.to.port`, message, toNode.id);
      return;
    }
    if (port.type !== fromType) {
      add(
        'type-mismatch',
        path,
        `Cannot connect ${fromSig.title} "${fromNode.id}" (${fromType}) to input "${port.name}" of ${toSig.title} "${toNode.id}" (${port.type}).`,
        toNode.id,
      );
    }
    const key = `${edge.to.node}\u0000${edge.to.port}`;
    if (!port.variadic && taken.has(key)) {
      add(
        'multiple-edges',
        path,
        `Input "${port.name}" of node "${toNode.id}" already has a connection (edge ${taken.get(key)}); an input takes one edge.`,
        toNode.id,
      );
    } else taken.set(key, i);
  });
}

/**
 * The longest chain of edges (counted in nodes, each weighing `weight(id)`) in an acyclic graph given in
 * topological order, the node it ends at, and whether a node weighing more than 1 lies on it.
 */
function deepestChain(
  order: readonly string[],
  edges: readonly GraphEdge[],
  weight: (id: string) => number,
): { end: string; length: number; throughInstance: boolean } {
  const depth = new Map<string, { length: number; heavy: boolean }>(
    order.map((id) => [id, { length: weight(id), heavy: weight(id) > 1 }]),
  );
  const next = new Map<string, string[]>();
  for (const e of edges) {
    if (!depth.has(e.from.node) || !depth.has(e.to.node)) continue;
    const list = next.get(e.from.node);
    if (list) list.push(e.to.node);
    else next.set(e.from.node, [e.to.node]);
  }
  let deepest = { end: order[0] ?? '', length: 0, throughInstance: false };
  for (const id of order) {
    const d = depth.get(id)!;
    if (d.length > deepest.length) deepest = { end: id, length: d.length, throughInstance: d.heavy };
    for (const to of next.get(id) ?? []) {
      const w = weight(to);
      if (depth.get(to)!.length < d.length + w) depth.set(to, { length: d.length + w, heavy: d.heavy || w > 1 });
    }
  }
  return deepest;
}
