import { nodeOutputType, OUTPUT_KIND, type Catalog, type ParamSpec } from '../signature.js';
import type { GraphEdge, GraphNode, ParamValue, PortType, SceneDocument, Vec3 } from '../types.js';
import { validateGraph } from '../validate.js';
import { documentCatalog } from './catalog.js';
import { definitionIdProblem } from './edit.js';
import { idAllocator } from './splice.js';
import {
  DEFINITION_OUTPUT_KIND,
  definitionKind,
  PARAM_KIND,
  SHAPE_KIND,
  type DefinitionParam,
  type GraphDefinition,
} from './types.js';

/** A param of a selected node to show on the new definition's instances. */
export interface ExposedParam {
  node: string;
  param: string;
  /** The name on the instance; a lowercase letter, then letters and digits. */
  name: string;
}

/** What `extractDefinition` needs besides the selection. */
export interface ExtractOptions {
  id: string;
  name: string;
  exposed?: readonly ExposedParam[];
}

/** The new document, and the ids of the definition and of the instance that replaced the selection. */
export type ExtractResult =
  { ok: true; doc: SceneDocument; definitionId: string; instanceId: string } | { ok: false; reason: string };

const NAME = /^[a-z][A-Za-z0-9]*$/;
const refuse = (reason: string): ExtractResult => ({ ok: false, reason });
const clone = (v: ParamValue): ParamValue => (Array.isArray(v) ? ([...v] as Vec3) : v);

/**
 * Makes a definition from selected nodes of the scene and puts one instance in their place, so the picture
 * stays the same. Edges from outside into the selection become the definition's inputs, one per outside
 * node: shape inputs for sdf edges, params for float / vec3 / colour edges (default: the value the fed param
 * had). `exposed` params of selected nodes (and any param an animation track targets) become params too,
 * with the node's current value as default and its range. Exactly one selected node's sdf output must leave
 * the selection (or, when nothing leaves, exactly one selected shape feeds no other selected node): it
 * becomes the instance's output. `catalog` holds the built-in kinds.
 *
 * @example
 * const r = extractDefinition(doc, ['s', 'u'], { id: 'blob', name: 'Blob' }, CATALOG);
 * if (r.ok) doc = r.doc; // nodes s and u are gone, node r.instanceId of kind "def.blob" took their place
 */
export function extractDefinition(
  doc: SceneDocument,
  nodeIds: readonly string[],
  options: ExtractOptions,
  catalog: Catalog,
): ExtractResult {
  const picked = new Set(nodeIds);
  const chosen = doc.nodes.filter((n) => picked.has(n.id));
  if (chosen.length === 0) return refuse('Select the nodes to make a definition from.');
  const missing = nodeIds.find((id) => !doc.nodes.some((n) => n.id === id));
  if (missing !== undefined) return refuse(`There is no node "${missing}" to put in a definition.`);
  if (chosen.some((n) => n.kind === OUTPUT_KIND)) return refuse('The Scene Output node cannot go into a definition.');
  const idProblem = definitionIdProblem(doc, options.id);
  if (idProblem) return refuse(idProblem);
  if (options.name.trim() === '') return refuse('A definition needs a name.');
  const kinds = documentCatalog(catalog, doc);
  const typeOf = (id: string): PortType | null => {
    const n = doc.nodes.find((m) => m.id === id)!;
    const sig = kinds.get(n.kind);
    return sig ? nodeOutputType(sig, n.params) : null;
  };

  const leaving = doc.edges.filter((e) => picked.has(e.from.node) && !picked.has(e.to.node));
  const results = [...new Set(leaving.map((e) => e.from.node))];
  if (results.length === 0) {
    const fed = new Set(
      doc.edges.filter((e) => picked.has(e.from.node) && picked.has(e.to.node)).map((e) => e.from.node),
    );
    results.push(...chosen.filter((n) => !fed.has(n.id) && typeOf(n.id) === 'sdf').map((n) => n.id));
  }
  if (results.length !== 1 || typeOf(results[0]) !== 'sdf') {
    const named = results.slice(0, 4).map((id) => `"${id}" (${typeOf(id) ?? 'unknown'})`);
    return refuse(
      `A definition has exactly one shape output, but ${results.length === 0 ? 'no shape' : named.join(', ')} ` +
        `${results.length === 1 ? 'leaves' : 'leave'} the selection. Select the nodes that make one shape.`,
    );
  }
  const result = results[0];

  // Inputs: one per outside node feeding the selection.
  const used = new Set(chosen.map((n) => n.id));
  const fresh = idAllocator(used);
  const names = new Set<string>();
  const freshName = (base: string) => {
    let name = NAME.test(base) ? base : 'input';
    for (let k = 2; names.has(name); k++) name = `${NAME.test(base) ? base : 'input'}${k}`;
    names.add(name);
    return name;
  };
  const shapes: string[] = [];
  const params: DefinitionParam[] = [];
  const inner: GraphNode[] = chosen.map((n) => ({ ...n, params: { ...n.params } }));
  const innerEdges: GraphEdge[] = [];
  const outerEdges: GraphEdge[] = [];
  const inputOf = new Map<string, { node: string; port: string }>();
  const outside = new Set(doc.nodes.filter((n) => !picked.has(n.id)).map((n) => n.id));
  let instanceId = `${options.id.slice(0, 40)}1`;
  for (let k = 2; outside.has(instanceId); k++) instanceId = `${options.id.slice(0, 40)}${k}`;
  const at = centre(chosen);
  const addParamNode = (name: string, near: GraphNode) => {
    const node = fresh(`param_${name}`);
    inner.push({
      id: node,
      kind: PARAM_KIND,
      params: { name },
      position: { x: near.position.x - 220, y: near.position.y },
    });
    return node;
  };
  for (const e of doc.edges) {
    const fromIn = picked.has(e.from.node);
    const toIn = picked.has(e.to.node);
    if (fromIn && toIn) innerEdges.push(e);
    if (fromIn || !toIn) continue;
    let input = inputOf.get(e.from.node);
    if (!input) {
      const type = typeOf(e.from.node);
      const target = chosen.find((n) => n.id === e.to.node)!;
      const name = freshName(e.to.port);
      if (type === 'sdf') {
        shapes.push(name);
        const node = fresh(`shape_${name}`);
        inner.push({
          id: node,
          kind: SHAPE_KIND,
          params: { name },
          position: { x: target.position.x - 220, y: target.position.y },
        });
        input = { node, port: name };
      } else {
        const spec = kinds.get(target.kind)?.params.find((p) => p.name === e.to.port);
        const param = spec && declared(spec, name, target.params[e.to.port]);
        if (!param)
          return refuse(
            `The edge into input "${e.to.port}" of node "${e.to.node}" cannot become a param of the definition.`,
          );
        params.push(param);
        input = { node: addParamNode(name, target), port: name };
      }
      inputOf.set(e.from.node, input);
      outerEdges.push({ from: e.from, to: { node: instanceId, port: name } });
    }
    innerEdges.push({ from: { node: input.node, port: 'out' }, to: e.to });
  }

  // Exposed params (and animated ones, which must stay reachable from the scene).
  const exposed = [...(options.exposed ?? [])];
  for (const { target } of doc.animation?.tracks ?? []) {
    if (!('node' in target) || !picked.has(target.node)) continue;
    if (!exposed.some((x) => x.node === target.node && x.param === target.param))
      exposed.push({ node: target.node, param: target.param, name: target.param });
  }
  const renamedTracks = new Map<string, string>();
  for (const x of exposed) {
    const target = chosen.find((n) => n.id === x.node);
    const spec = target && kinds.get(target.kind)?.params.find((p) => p.name === x.param);
    if (!target || !spec) return refuse(`Node "${x.node}" in the selection has no param "${x.param}" to expose.`);
    if (innerEdges.some((e) => e.to.node === x.node && e.to.port === x.param))
      return refuse(`Param "${x.param}" of node "${x.node}" is driven by an edge, so it cannot be exposed as well.`);
    if (!NAME.test(x.name))
      return refuse(`"${x.name}" is not a valid param name (a lowercase letter, then letters and digits).`);
    const name = names.has(x.name) ? freshName(x.name) : (names.add(x.name), x.name);
    const param = declared(spec, name, target.params[x.param]);
    if (!param)
      return refuse(
        `Param "${x.param}" of node "${x.node}" is a ${spec.type}; only float, vec3 and colour params can be exposed.`,
      );
    params.push(param);
    innerEdges.push({ from: { node: addParamNode(name, target), port: 'out' }, to: { node: x.node, port: x.param } });
    renamedTracks.set(`${x.node}\u0000${x.param}`, name);
  }
  const resultNode = chosen.find((n) => n.id === result)!;
  const outputId = fresh('output');
  inner.push({
    id: outputId,
    kind: DEFINITION_OUTPUT_KIND,
    params: {},
    position: { x: resultNode.position.x + 240, y: resultNode.position.y },
  });
  innerEdges.push({ from: { node: result, port: 'out' }, to: { node: outputId, port: 'shape' } });

  const def: GraphDefinition = {
    id: options.id,
    name: options.name,
    params,
    shapes,
    graph: { nodes: inner, edges: innerEdges, output: outputId },
  };
  const instance: GraphNode = {
    id: instanceId,
    kind: definitionKind(options.id),
    params: Object.fromEntries(params.map((p) => [p.name, clone(p.default)])),
    position: at,
  };
  const first = doc.nodes.findIndex((n) => picked.has(n.id));
  const nodes = doc.nodes.filter((n) => !picked.has(n.id));
  nodes.splice(doc.nodes.slice(0, first).filter((n) => !picked.has(n.id)).length, 0, instance);
  const edges: GraphEdge[] = [];
  for (const e of doc.edges) {
    if (picked.has(e.to.node)) continue;
    edges.push(picked.has(e.from.node) ? { from: { node: instanceId, port: 'out' }, to: e.to } : e);
  }
  edges.push(...outerEdges);
  const out: SceneDocument = { ...doc, nodes, edges, definitions: [...(doc.definitions ?? []), def] };
  if (doc.animation) {
    const tracks = doc.animation.tracks.map((t) => {
      const name = 'node' in t.target ? renamedTracks.get(`${t.target.node}\u0000${t.target.param}`) : undefined;
      return name !== undefined ? { ...t, target: { node: instanceId, param: name } } : t;
    });
    out.animation = { ...doc.animation, tracks };
  }
  const checked = validateGraph(out, catalog);
  if (!checked.ok) return refuse(`The definition cannot be made: ${checked.errors[0].message}`);
  return { ok: true, doc: out, definitionId: options.id, instanceId };
}

/** A definition param standing for param `spec` of a selected node, named `name`, its default `value`. */
function declared(spec: ParamSpec, name: string, value: ParamValue | undefined): DefinitionParam | null {
  switch (spec.type) {
    case 'float':
      return {
        name,
        type: 'float',
        default: typeof value === 'number' ? value : spec.default,
        min: spec.min,
        max: spec.max,
      };
    case 'vec3': {
      const range = {
        ...(spec.min !== undefined ? { min: spec.min } : {}),
        ...(spec.max !== undefined ? { max: spec.max } : {}),
      };
      return { name, type: 'vec3', default: Array.isArray(value) ? ([...value] as Vec3) : [...spec.default], ...range };
    }
    case 'color':
      return { name, type: 'color', default: Array.isArray(value) ? ([...value] as Vec3) : [...spec.default] };
    default:
      return null;
  }
}

/** Where the instance goes: the middle of the selection, on whole units. */
function centre(nodes: readonly GraphNode[]): { x: number; y: number } {
  const sum = nodes.reduce((s, n) => ({ x: s.x + n.position.x, y: s.y + n.position.y }), { x: 0, y: 0 });
  return { x: Math.round(sum.x / nodes.length), y: Math.round(sum.y / nodes.length) };
}
