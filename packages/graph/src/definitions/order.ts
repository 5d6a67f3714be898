import type { SceneDocument } from '../types.js';
import { definitionIdOf, type Definition } from './types.js';

/** Dependency order of a document's definitions, or the cycle that prevents one. */
export type DefinitionOrder =
  | { ok: true; order: string[] }
  | {
      ok: false;
      /** The definition ids around the loop, first id repeated at the end: `['a', 'b', 'a']`. */
      cycle: string[];
      /** `Definition "a" uses itself: a -> b -> a.` */
      message: string;
    };

/**
 * The ids of the definitions that `def`'s graph instantiates, each once, in the order their first
 * instance appears (GLSL definitions use none). Ids the document does not define are included too.
 */
export function definitionUses(def: Definition): string[] {
  if (!def.graph) return [];
  const used = new Set<string>();
  for (const node of def.graph.nodes) {
    const id = definitionIdOf(node.kind);
    if (id !== null) used.add(id);
  }
  return [...used];
}

/**
 * Orders a document's definitions so each comes after every definition it uses (depth-first, following
 * document order, so the order is deterministic). When a definition uses itself, directly or through
 * others, returns that cycle instead, as found from the first definition on it in document order.
 * Uses of ids the document does not define are ignored here (validation reports them).
 *
 * @example
 * definitionOrder(doc); // { ok: false, cycle: ['a', 'b', 'a'], message: 'Definition "a" uses itself: a -> b -> a.' }
 */
export function definitionOrder(doc: Pick<SceneDocument, 'definitions'>): DefinitionOrder {
  const defs = new Map((doc.definitions ?? []).map((d) => [d.id, d]));
  const state = new Map<string, 'open' | 'done'>();
  const order: string[] = [];
  const path: string[] = [];
  // Recursion is bounded by LIMITS.definitions (200), far below the stack's depth.
  const visit = (id: string): string[] | null => {
    const seen = state.get(id);
    if (seen === 'done') return null;
    if (seen === 'open') return [...path.slice(path.indexOf(id)), id];
    state.set(id, 'open');
    path.push(id);
    for (const dep of definitionUses(defs.get(id)!)) {
      if (!defs.has(dep)) continue;
      const cycle = visit(dep);
      if (cycle) return cycle;
    }
    path.pop();
    state.set(id, 'done');
    order.push(id);
    return null;
  };
  for (const id of defs.keys()) {
    const cycle = visit(id);
    if (cycle) {
      const shown = cycle.length > 12 ? [...cycle.slice(0, 11), '...', cycle[cycle.length - 1]] : cycle;
      return { ok: false, cycle, message: `Definition "${cycle[0]}" uses itself: ${shown.join(' -> ')}.` };
    }
  }
  return { ok: true, order };
}
