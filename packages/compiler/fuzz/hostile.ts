import { defaultParams, type GraphEdge, type GraphNode } from '@sdfgraph/graph';
import { CATALOG, KINDS } from '@sdfgraph/compiler';
import { locations, setAt, type Doc } from './mutate.js';
import type { Rng } from './random.js';

/*
 * Builders for hostile files: raw text and bytes (encodings, truncation, prototype keys, deep nesting)
 * and documents at or past the size limits.
 */

/** The UTF-8 bytes of `text`. */
export const utf8 = (text: string): Uint8Array => new TextEncoder().encode(text);

/** JSON text in one of the layouts real files have: compact, two spaces, tabs, CRLF line ends. */
export function jsonText(rng: Rng, value: unknown): string {
  const text = JSON.stringify(value, null, rng.pick([0, 2, '\t']));
  return rng.chance(0.2) ? text.replace(/\n/g, '\r\n') + '\r\n' : text + (rng.chance(0.5) ? '\n' : '');
}

/** The same data with every object's keys in a random order (a file written by another tool). */
export function shuffleKeys(rng: Rng, value: unknown): unknown {
  if (Array.isArray(value)) return value.map((v) => shuffleKeys(rng, v));
  if (value === null || typeof value !== 'object') return value;
  const entries = Object.entries(value);
  for (let i = entries.length - 1; i > 0; i--) {
    const j = rng.int(i + 1);
    [entries[i], entries[j]] = [entries[j], entries[i]];
  }
  return Object.fromEntries(entries.map(([k, v]) => [k, shuffleKeys(rng, v)]));
}

const objectLocations = (doc: unknown) =>
  [[], ...locations(doc)].filter((p) => {
    const v = p.reduce<unknown>((o, k) => (o as Record<string | number, unknown>)[k], doc);
    return v !== null && typeof v === 'object' && !Array.isArray(v);
  });

/**
 * JSON text with `key` as an own property of a random object (as JSON.parse makes it): an object
 * literal in code cannot hold `__proto__` as an own key, so the key goes in as text.
 */
export function withKeyInText(rng: Rng, doc: Doc, key: string): string {
  const marker = '__fuzz_marker_key__';
  const path = rng.pick(objectLocations(doc));
  const value = rng.pick<unknown>([{ polluted: true }, 1, 'x', [1, 2, 3], { x: { polluted: true } }]);
  const target = path.reduce<unknown>((o, k) => (o as Record<string | number, unknown>)[k], doc) as Record<
    string,
    unknown
  >;
  target[marker] = value;
  return jsonText(rng, doc).replace(`"${marker}"`, JSON.stringify(key));
}

/** Byte sequences that are not UTF-8: stray bytes, lone continuations, overlong forms, surrogates, past U+10FFFF. */
export const BAD_UTF8: readonly number[][] = [
  [0xff],
  [0xfe],
  [0x80],
  [0xbf, 0xbf],
  [0xc0, 0xaf],
  [0xc1, 0xbf],
  [0xe0, 0x80, 0x80],
  [0xed, 0xa0, 0x80],
  [0xf8, 0x88, 0x80, 0x80, 0x80],
  [0xf4, 0x90, 0x80, 0x80],
  [0xe2, 0x82],
];

/** The bytes of `text` with one bad sequence spliced in at a random place (or at the very end). */
export function invalidUtf8(rng: Rng, text: string): Uint8Array {
  const bytes = utf8(text);
  const bad = rng.pick(BAD_UTF8);
  const at = rng.chance(0.2) ? bytes.length : rng.int(bytes.length + 1);
  const out = new Uint8Array(bytes.length + bad.length);
  out.set(bytes.subarray(0, at));
  out.set(bad, at);
  out.set(bytes.subarray(at), at + bad.length);
  return out;
}

/** Nested arrays `[[[...1...]]]` (or objects `{"a":{"a":...}}`) `depth` deep, as text. */
export function nestedText(depth: number, objects: boolean): string {
  return objects ? '{"a":'.repeat(depth) + '1' + '}'.repeat(depth) : '['.repeat(depth) + '1' + ']'.repeat(depth);
}

/** The same nesting as a value, built without recursion. */
export function nestedValue(depth: number, objects: boolean): unknown {
  let v: unknown = 1;
  for (let i = 0; i < depth; i++) v = objects ? { a: v } : [v];
  return v;
}

/** Puts a `depth`-deep nesting at a random place in `doc`: as text (spliced into the JSON) or as a value. */
export function withNesting(
  rng: Rng,
  doc: Doc,
  depth: number,
  objects: boolean,
  asText: boolean,
): { text?: string; value?: Doc; where: string } {
  const path = rng.pick(locations(doc));
  const marker = '__fuzz_marker_deep__';
  if (asText) {
    setAt(doc, path, marker);
    return { text: JSON.stringify(doc).replace(`"${marker}"`, nestedText(depth, objects)), where: path.join('.') };
  }
  setAt(doc, path, nestedValue(depth, objects));
  return { value: doc, where: path.join('.') };
}

const node = (id: string, kind: string, y = 0): GraphNode => ({
  id,
  kind,
  params: defaultParams(CATALOG.get(kind)!),
  position: { x: 0, y },
});
const edge = (from: string, to: string, port: string): GraphEdge => ({
  from: { node: from, port: 'out' },
  to: { node: to, port },
});
const scene = (nodes: GraphNode[], edges: GraphEdge[], into: string): Doc =>
  ({
    format: 'sdfgraph',
    version: 1,
    nodes: [...nodes, node('out', 'scene.output')],
    edges: [...edges, edge(into, 'out', 'shape')],
    output: 'out',
  }) as Doc;

const PRIMITIVES = KINDS.filter((k) => k.role === 'primitive' && k.category === 'primitives').map((k) => k.id);

/** `count` primitives of random kinds in one n-ary union: a wide but shallow valid scene. */
export function wideUnion(rng: Rng, count: number): Doc {
  const nodes = [node('u', 'op.unionN')];
  const edges: GraphEdge[] = [];
  for (let i = 0; i < count; i++) {
    nodes.push(node(`s${i}`, rng.pick(PRIMITIVES), i));
    edges.push(edge(`s${i}`, 'u', 'shapes'));
  }
  return scene(nodes, edges, 'u');
}

/** A chain `length` nodes deep (counting the output) of one operator over a sphere. */
export function chain(length: number, kind: 'domain.translate' | 'mat.material' | 'op.smoothUnion' | 'value.add'): Doc {
  const nodes = [node('s', 'sdf.sphere')];
  const edges: GraphEdge[] = [];
  if (kind === 'value.add') {
    nodes.push(node('v0', 'value.number'));
    for (let i = 1; i < length - 2; i++) {
      nodes.push(node(`v${i}`, kind, i));
      edges.push(edge(`v${i - 1}`, `v${i}`, 'a'));
    }
    edges.push(edge(`v${length - 3}`, 's', 'radius'));
    return scene(nodes, edges, 's');
  }
  let prev = 's';
  for (let i = 0; i < length - 2; i++) {
    nodes.push(node(`c${i}`, kind, i));
    edges.push(edge(prev, `c${i}`, kind === 'op.smoothUnion' ? 'a' : 'shape'));
    if (kind === 'op.smoothUnion') edges.push(edge('s', `c${i}`, 'b'));
    prev = `c${i}`;
  }
  return scene(nodes, edges, prev);
}

/**
 * Each level uses the previous level twice; with `moved`, once through a translate, so the shared
 * shape is needed at 2^levels different points (valid, but the shader would explode).
 */
export function diamond(levels: number, moved: boolean, values = false): Doc {
  const nodes = [node('s', 'sdf.sphere')];
  const edges: GraphEdge[] = [];
  if (values) {
    nodes.push(node('v0', 'value.number'));
    for (let i = 1; i <= levels; i++) {
      nodes.push(node(`v${i}`, 'value.add', i));
      edges.push(edge(`v${i - 1}`, `v${i}`, 'a'), edge(`v${i - 1}`, `v${i}`, 'b'));
    }
    edges.push(edge(`v${levels}`, 's', 'radius'));
    return scene(nodes, edges, 's');
  }
  let prev = 's';
  for (let i = 0; i < levels; i++) {
    nodes.push(node(`d${i}`, 'op.smoothUnion', i));
    if (moved) {
      // a different offset per level, so baking cannot fold the moves away
      nodes.push({ ...node(`t${i}`, 'domain.translate', i), params: { offset: [0.01 * (i + 1), 0, 0] } });
      edges.push(edge(prev, `t${i}`, 'shape'), edge(`t${i}`, `d${i}`, 'b'));
    } else edges.push(edge(prev, `d${i}`, 'b'));
    edges.push(edge(prev, `d${i}`, 'a'));
    prev = `d${i}`;
  }
  return scene(nodes, edges, prev);
}

/** `count` spheres (far past the node limit) plus the output. */
export function manyNodes(count: number): Doc {
  const nodes: GraphNode[] = [];
  for (let i = 0; i < count; i++) nodes.push(node(`n${i}`, 'sdf.sphere', i));
  return scene(nodes, [], 'n0');
}

/** A small scene with `count` extra edges: dangling ones, or repeats of a valid edge into the n-ary union. */
export function manyEdges(count: number, dangling: boolean): Doc {
  const doc = scene([node('u', 'op.unionN'), node('s', 'sdf.sphere')], [edge('s', 'u', 'shapes')], 'u');
  for (let i = 0; i < count; i++)
    doc.edges.push(dangling ? edge(`ghost${i}`, 'u', 'shapes') : edge('s', 'u', 'shapes'));
  return doc;
}
