import { checkGraph } from '../checkGraph.js';
import { checkParam } from '../checkParam.js';
import { LIMITS } from '../limits.js';
import { error, quote, type Report } from '../report.js';
import type { Catalog } from '../signature.js';
import type { GraphNode, SceneDocument } from '../types.js';
import { definitionParamSpec, documentCatalog, innerCatalog } from './catalog.js';
import { definitionOrder } from './order.js';
import { definitionIdOf, definitionKind, RESERVED_DEFINITION_IDS, type Definition } from './types.js';

/** What checking the definitions learnt that the scene graph's check needs. */
export interface DefinitionsMeasure {
  /** Nodes one instance stands for in a chain, by instance kind (for the depth limit). */
  depthOf: Map<string, number>;
  /** Nodes one instance stands for once expanded, by instance kind (for the expansion limit). */
  sizeOf: Map<string, number>;
}

/**
 * Checks a document's definitions (already structurally valid): unique, unreserved ids; params and shapes
 * with unique names and defaults inside their ranges; no definition using itself; and each graph body
 * through the same rules as the scene's graph, with its own catalog (`base` plus instance kinds plus the
 * definition's `def.param` / `def.shape` / `def.output`). Paths look like `definitions[0].graph.nodes[2].params.radius`.
 */
export function checkDefinitions(doc: SceneDocument, base: Catalog, report: Report): DefinitionsMeasure {
  const defs = doc.definitions ?? [];
  const measure: DefinitionsMeasure = { depthOf: new Map(), sizeOf: new Map() };
  if (defs.length === 0) return measure;
  const firstIndex = new Map<string, number>();
  defs.forEach((def, i) => {
    if (firstIndex.has(def.id))
      report.add(
        error(
          'duplicate-definition',
          `definitions[${i}].id`,
          `Definition id "${def.id}" is used by more than one definition.`,
        ),
      );
    else firstIndex.set(def.id, i);
    if (RESERVED_DEFINITION_IDS.includes(def.id))
      report.add(
        error(
          'reserved-definition',
          `definitions[${i}].id`,
          `Definition id "${def.id}" is reserved: "${definitionKind(def.id)}" is a built-in kind of definition graphs.`,
        ),
      );
    checkHead(def, i, report);
  });
  const ordered = definitionOrder(doc);
  if (!ordered.ok) {
    const at = firstIndex.get(ordered.cycle[0])!;
    report.add(error('definition-cycle', `definitions[${at}]`, ordered.message, undefined, ordered.cycle[0]));
  }
  // Dependencies first, so each graph's depth and size limits see the measures of the instances it holds.
  const order = ordered.ok ? ordered.order : [...firstIndex.keys()];
  checkGlslTotal(defs, report);
  const withInstances = documentCatalog(base, doc);
  for (const id of order) {
    const i = firstIndex.get(id)!;
    const def = defs[i];
    const kind = definitionKind(id);
    if (!def.graph) {
      measure.depthOf.set(kind, 1);
      measure.sizeOf.set(kind, 1);
      continue;
    }
    const catalog = innerCatalog(withInstances, def);
    const declares = { params: def.params.length > 0, shapes: def.shapes.length > 0 };
    const prefix = `definitions[${i}].graph.`;
    const { depth } = checkGraph(def.graph, catalog, report, {
      prefix,
      definition: id,
      declares,
      depthOf: measure.depthOf,
    });
    measure.depthOf.set(kind, Math.max(depth, 1));
    const size = expandedSize(def.graph.nodes, measure.sizeOf);
    measure.sizeOf.set(kind, size);
    if (size > LIMITS.expandedNodes)
      report.add(
        error(
          'too-large',
          `definitions[${i}]`,
          `Definition "${id}" expands to ${describeCount(size)} nodes once the instances in it are replaced by their ` +
            `definitions' nodes; at most ${LIMITS.expandedNodes} are allowed.`,
          undefined,
          id,
        ),
      );
  }
  return measure;
}

/**
 * Refuses a document whose GLSL bodies together exceed LIMITS.glslTotalLength characters, naming the first
 * definition past it. Only bodies the checker parses count: longer ones are refused unparsed.
 */
function checkGlslTotal(defs: readonly Definition[], report: Report): void {
  let total = 0;
  for (const [i, def] of defs.entries()) {
    const length = def.glsl?.code.length ?? 0;
    if (length > LIMITS.glslParsedLength) continue;
    total += length;
    if (total <= LIMITS.glslTotalLength) continue;
    report.add(
      error(
        'too-large',
        `definitions[${i}].glsl.code`,
        `Definition ${quote(def.id)}: the GLSL code of this document's definitions comes to more than ` +
          `${LIMITS.glslTotalLength} characters with this one; at most ${LIMITS.glslTotalLength} are allowed in one ` +
          `scene, since every body is checked when the file opens.`,
        undefined,
        def.id,
      ),
    );
    return;
  }
}

/** Nodes a graph stands for once every instance in it is replaced by its definition's nodes. */
export function expandedSize(nodes: readonly GraphNode[], sizeOf: ReadonlyMap<string, number>): number {
  let total = 0;
  for (const node of nodes) total += definitionIdOf(node.kind) !== null ? (sizeOf.get(node.kind) ?? 1) : 1;
  return total;
}

/** A count that nesting may have made astronomically large, in words a user can read. */
export const describeCount = (n: number): string => (n < 1e9 ? String(n) : 'more than a billion');

/** Checks one definition's params and shapes: unique names (they share the instance's ports), sane ranges. */
function checkHead(def: Definition, i: number, report: Report): void {
  const lead = `Definition ${quote(def.id)}:`;
  const add = (code: string, path: string, message: string) =>
    report.add(error(code, `definitions[${i}].${path}`, `${lead} ${message}`, undefined, def.id));
  const names = new Set<string>();
  const claim = (name: string, path: string) => {
    if (names.has(name)) add('duplicate-name', path, `the name "${name}" is used by more than one param or shape.`);
    names.add(name);
  };
  def.shapes.forEach((name, j) => claim(name, `shapes[${j}]`));
  def.params.forEach((p, j) => {
    claim(p.name, `params[${j}].name`);
    if (p.type !== 'color' && p.min !== undefined && p.max !== undefined && p.min > p.max)
      add('bad-range', `params[${j}]`, `param "${p.name}" has min ${p.min} greater than max ${p.max}.`);
    else {
      const problem = checkParam(definitionParamSpec(p), p.default);
      if (problem) add('bad-default', `params[${j}].default`, `the default of param "${p.name}" ${problem}.`);
    }
  });
}
