import fc from 'fast-check';
import { LIMITS, type SceneDocument } from '@sdfgraph/graph';
import { documentArb } from '../testing/arbitraries.js';
import {
  chain,
  diamond,
  invalidUtf8,
  jsonText,
  manyEdges,
  manyNodes,
  shuffleKeys,
  utf8,
  wideUnion,
  withKeyInText,
  withNesting,
} from './hostile.js';
import * as m from './mutate.js';
import type { Doc, Mutation } from './mutate.js';
import { Rng } from './random.js';
import { jsOnlyValue } from './jsValues.js';

/** What one case hands to the system: file text, file bytes, or a value built in code (the editor's path). */
export type FuzzInput =
  { type: 'text'; text: string } | { type: 'bytes'; bytes: Uint8Array } | { type: 'object'; value: unknown };

/** What the oracle must see, beyond "accepted and compiles, or rejected with good diagnostics". */
export interface Expectation {
  ok: boolean;
  /** A substring of some error message (e.g. the size limit's). */
  message?: string;
}

/** One generated (or saved) case: its class, what was done, the input and what must come of it. */
export interface FuzzCase {
  /** The fault class (an id of FAULTS). */
  fault: string;
  /** What was done, for the report and the fixture file. */
  note: string;
  input: FuzzInput;
  expect?: Expectation;
  /** The value throws when read (a throwing getter or proxy), so an "unreadable" diagnostic is right. */
  throwsOnRead?: boolean;
}

/** A valid document the mutations start from (every preset, plus random ones). */
export interface SeedDocument {
  id: string;
  document: SceneDocument;
}

interface Ctx {
  rng: Rng;
  seeds: readonly SeedDocument[];
  index: number;
}
type Made = Omit<FuzzCase, 'fault'>;

/** A fault class: how often it is drawn, and how a case of it is made. */
export interface Fault {
  id: string;
  /** Relative frequency; heavy classes (large inputs) are drawn rarely. */
  weight: number;
  /** One line for docs/reliability.md and the run summary. */
  doc: string;
  make: (ctx: Ctx) => Made;
}

/** The document a mutation starts from: the presets in turn for the first cases, then presets or random valid graphs. */
function base(ctx: Ctx): { doc: Doc; from: string } {
  const { rng, seeds, index } = ctx;
  if (seeds.length > 0 && (index < seeds.length * 8 ? index % 2 === 0 : rng.chance(0.5))) {
    const seed = index < seeds.length * 8 ? seeds[(index >> 1) % seeds.length] : rng.pick(seeds);
    return { doc: structuredClone(seed.document) as Doc, from: `preset ${seed.id}` };
  }
  return { doc: fc.sample(documentArb, { numRuns: 1, seed: rng.seed() })[0] as Doc, from: 'random graph' };
}

/** A document as text, bytes or the object itself. */
function present(rng: Rng, doc: unknown, note: string, objectOk = true): Made {
  const r = rng.int(objectOk ? 3 : 2);
  if (r === 0) return { note: `${note} (text)`, input: { type: 'text', text: jsonText(rng, doc) } };
  if (r === 1) return { note: `${note} (bytes)`, input: { type: 'bytes', bytes: utf8(jsonText(rng, doc)) } };
  return { note: `${note} (object)`, input: { type: 'object', value: doc } };
}

const mutation =
  (fn: Mutation, expectOk?: boolean) =>
  (ctx: Ctx): Made => {
    const { doc, from } = base(ctx);
    const made = present(ctx.rng, doc, `${from}: ${fn(ctx.rng, doc)}`);
    return expectOk === undefined ? made : { ...made, expect: { ok: expectOk } };
  };

const MB = 1024 * 1024;

/** Every fault class the suite produces. The first cases of a run take each class once, in this order. */
export const FAULTS: readonly Fault[] = [
  {
    id: 'valid-random',
    weight: 6,
    doc: 'random valid graphs (fast-check `documentArb`) as text, bytes or objects',
    make: (ctx) => ({
      ...present(ctx.rng, fc.sample(documentArb, { numRuns: 1, seed: ctx.rng.seed() })[0], 'random graph'),
      expect: { ok: true },
    }),
  },
  {
    id: 'valid-reformatted',
    weight: 2,
    doc: 'presets re-indented (tabs, CRLF), with keys in random order',
    make: (ctx) => {
      const seed = ctx.seeds[ctx.index % ctx.seeds.length] ?? {
        id: 'random',
        document: fc.sample(documentArb, { numRuns: 1, seed: ctx.rng.seed() })[0],
      };
      return {
        ...present(ctx.rng, shuffleKeys(ctx.rng, seed.document), `preset ${seed.id} reformatted`),
        expect: { ok: true },
      };
    },
  },
  {
    id: 'valid-driven-params',
    weight: 3,
    doc: 'value-node chains (Number, Time, Add, Sin ...) driving float, vec3 and colour params',
    make: mutation(m.paramEdgeValid),
  },
  { id: 'deleted-field', weight: 4, doc: 'a random field or list element deleted', make: mutation(m.deleteField) },
  {
    id: 'wrong-type',
    weight: 4,
    doc: 'a random value replaced by one of another JSON type',
    make: mutation(m.wrongType),
  },
  {
    id: 'huge-number',
    weight: 3,
    doc: 'a number set to 1e308, -1e308, 1e21, 2^53+2, 5e-324, -0 or just past 10^6',
    make: mutation(m.hugeNumber),
  },
  {
    id: 'non-finite',
    weight: 2,
    doc: 'NaN, Infinity or -Infinity in an object, or 1e999 in text (JSON.parse makes it Infinity)',
    make: (ctx) => {
      const { doc, from } = base(ctx);
      if (ctx.rng.chance(0.5))
        return {
          note: `${from}: ${m.nonFinite(ctx.rng, doc)} (object)`,
          input: { type: 'object', value: doc },
          expect: { ok: false },
        };
      const path = ctx.rng.pick(
        m
          .locations(doc)
          .filter(
            (p) => typeof p.reduce<unknown>((o, k) => (o as Record<string | number, unknown>)[k], doc) === 'number',
          ),
      );
      m.setAt(doc, path, '__fuzz_marker_number__');
      const text = JSON.stringify(doc).replace('"__fuzz_marker_number__"', ctx.rng.pick(['1e999', '-1e999']));
      return {
        note: `${from}: ${path.join('.')} written as 1e999 (text)`,
        input: { type: 'text', text },
        expect: { ok: false },
      };
    },
  },
  {
    id: 'unknown-kind',
    weight: 3,
    doc: 'node kinds that do not exist: misspelt, empty, 65 characters, control characters, `constructor`',
    make: mutation(m.unknownKind, false),
  },
  {
    id: 'self-edge',
    weight: 2,
    doc: 'an edge from a node into one of its own inputs',
    make: mutation(m.selfEdge, false),
  },
  { id: 'cycle', weight: 2, doc: 'an edge that closes a loop of one to five nodes', make: mutation(m.cycle, false) },
  {
    id: 'duplicate-id',
    weight: 2,
    doc: 'two nodes with one id (renamed, or the same node listed twice)',
    make: mutation(m.duplicateId, false),
  },
  {
    id: 'duplicate-edge',
    weight: 2,
    doc: 'an edge listed twice (rejected unless into the n-ary union)',
    make: mutation(m.duplicateEdge),
  },
  {
    id: 'param-edge-type',
    weight: 3,
    doc: 'edges into params from values of the wrong type, and into int/bool/enum params (no ports)',
    make: mutation(m.paramEdgeWrongType, false),
  },
  {
    id: 'fractional-int',
    weight: 2,
    doc: 'iteration counts such as 2.5 or 1e-9 + min',
    make: mutation(m.fractionalInt, false),
  },
  {
    id: 'iteration-cap',
    weight: 2,
    doc: 'iteration counts at their hard cap (accepted, compiled) and past it (max + 1, 10 max, 1e6, 2^31, min - 1)',
    make: mutation(m.iterationCap),
  },
  {
    id: 'out-of-range',
    weight: 2,
    doc: 'float, vec3 and colour params just outside their range; camera fov outside 10..120',
    make: mutation(m.outOfRange, false),
  },
  {
    id: 'bad-version',
    weight: 1,
    doc: 'format version 0, 2, 1.5, "1", -1, null, 1e308 or missing',
    make: mutation(m.badVersion, false),
  },
  {
    id: 'bad-edge',
    weight: 2,
    doc: 'edges with unknown ports or nodes, reversed, with extra fields, or from a value into the output',
    make: mutation(m.badEdge, false),
  },
  {
    id: 'combined',
    weight: 4,
    doc: 'two to four of the breaking mutations at once',
    make: (ctx) => {
      const { doc, from } = base(ctx);
      const notes: string[] = [];
      for (let k = 2 + ctx.rng.int(3); k > 0; k--) {
        try {
          notes.push(ctx.rng.pick(m.BREAKING)(ctx.rng, doc));
        } catch {
          notes.push('(a mutation did not apply to the broken document)');
        }
      }
      return present(ctx.rng, doc, `${from}: ${notes.join('; ')}`);
    },
  },
  {
    id: 'proto-key',
    weight: 3,
    doc: '`__proto__`, `constructor` and `prototype` as own keys anywhere (JSON text, or objects from JSON.parse)',
    make: (ctx) => {
      const { doc, from } = base(ctx);
      const key = ctx.rng.pick(['__proto__', '__proto__', 'constructor', 'prototype']);
      const text = withKeyInText(ctx.rng, doc, key);
      const note = `${from}: own key ${key}`;
      const r = ctx.rng.int(3);
      if (r === 0) return { note: `${note} (text)`, input: { type: 'text', text }, expect: { ok: false } };
      if (r === 1)
        return { note: `${note} (bytes)`, input: { type: 'bytes', bytes: utf8(text) }, expect: { ok: false } };
      return {
        note: `${note} (object from JSON.parse)`,
        input: { type: 'object', value: JSON.parse(text) },
        expect: { ok: false },
      };
    },
  },
  {
    id: 'invalid-utf8',
    weight: 2,
    doc: 'stray, overlong, surrogate and cut-off UTF-8 sequences in the file bytes',
    make: (ctx) => {
      const { doc, from } = base(ctx);
      return {
        note: `${from}: bad UTF-8 bytes`,
        input: { type: 'bytes', bytes: invalidUtf8(ctx.rng, jsonText(ctx.rng, doc)) },
        expect: { ok: false, message: 'UTF-8' },
      };
    },
  },
  {
    id: 'truncated',
    weight: 3,
    doc: 'files cut short at a random byte (also inside a multi-byte character)',
    make: (ctx) => {
      const { doc, from } = base(ctx);
      doc.name = 'Größe 🌀 ∑';
      const bytes = utf8(jsonText(ctx.rng, doc).trimEnd());
      const cut = bytes.subarray(0, ctx.rng.int(bytes.length));
      if (ctx.rng.chance(0.5))
        return {
          note: `${from}: cut at byte ${cut.length} of ${bytes.length} (bytes)`,
          input: { type: 'bytes', bytes: cut },
          expect: { ok: false },
        };
      const text = new TextDecoder().decode(cut);
      return {
        note: `${from}: cut at byte ${cut.length} of ${bytes.length} (text)`,
        input: { type: 'text', text },
        expect: { ok: false },
      };
    },
  },
  {
    id: 'bom',
    weight: 2,
    doc: 'a UTF-8 byte order mark before valid files (accepted); UTF-16 files and doubled marks (rejected)',
    make: (ctx) => {
      const { doc, from } = base(ctx);
      const text = jsonText(ctx.rng, doc);
      const r = ctx.rng.int(5);
      if (r === 0)
        return { note: `${from}: BOM + text`, input: { type: 'text', text: `\uFEFF${text}` }, expect: { ok: true } };
      if (r === 1)
        return {
          note: `${from}: BOM + bytes`,
          input: { type: 'bytes', bytes: utf8(`\uFEFF${text}`) },
          expect: { ok: true },
        };
      if (r === 2)
        return {
          note: `${from}: two BOMs (text)`,
          input: { type: 'text', text: `\uFEFF\uFEFF${text}` },
          expect: { ok: false },
        };
      const utf16 = new Uint8Array(2 + text.length * 2);
      utf16.set([0xff, 0xfe]);
      for (let i = 0; i < text.length; i++) utf16.set([text.charCodeAt(i) & 0xff, text.charCodeAt(i) >> 8], 2 + i * 2);
      return {
        note: `${from}: UTF-16 LE with BOM (bytes)`,
        input: { type: 'bytes', bytes: utf16 },
        expect: { ok: false },
      };
    },
  },
  {
    id: 'garbage',
    weight: 2,
    doc: 'empty files, bare JSON values, JSON with comments, NaN literals, trailing commas, random bytes',
    make: (ctx) => {
      const { rng } = ctx;
      const texts = [
        '',
        ' \n',
        'null',
        '[]',
        '{}',
        '"sdfgraph"',
        '1',
        'true',
        '{"format":"sdfgraph"}',
        '{"format": "sdfgraph", // comment\n"version": 1}',
        '{"a": NaN}',
        "{'format': 'sdfgraph'}",
        '{"format":"sdfgraph","version":1,}',
        '\u0000',
      ];
      if (rng.chance(0.3)) {
        const bytes = new Uint8Array(rng.int(200));
        for (let i = 0; i < bytes.length; i++) bytes[i] = rng.int(256);
        return { note: `${bytes.length} random bytes`, input: { type: 'bytes', bytes }, expect: { ok: false } };
      }
      const text = rng.chance(0.5)
        ? rng.pick(texts)
        : (JSON.stringify(fc.sample(fc.jsonValue({ maxDepth: 4 }), { numRuns: 1, seed: rng.seed() })[0]) ?? '');
      return {
        note: `text ${JSON.stringify(text.slice(0, 40))}`,
        input: { type: 'text', text },
        expect: { ok: false },
      };
    },
  },
  {
    id: 'random-json',
    weight: 2,
    doc: 'random JSON values, alone or as the fields of an sdfgraph document',
    make: (ctx) => {
      const value = fc.sample(fc.jsonValue({ maxDepth: 4 }), { numRuns: 1, seed: ctx.rng.seed() })[0];
      const doc = ctx.rng.chance(0.5)
        ? value
        : { format: 'sdfgraph', version: 1, ...(typeof value === 'object' && value !== null ? value : { value }) };
      return { ...present(ctx.rng, doc, 'random JSON'), expect: { ok: false } };
    },
  },
  {
    id: 'js-values',
    weight: 3,
    doc:
      'values only code can build: undefined, sparse arrays, null-prototype and frozen objects, Date, Map, ' +
      'functions, symbols, bigint, shared and cyclic references, throwing getters and proxies',
    make: (ctx) => {
      const { doc, from } = base(ctx);
      const made = jsOnlyValue(ctx.rng, doc);
      return {
        note: `${from}: ${made.note} (object)`,
        input: { type: 'object', value: made.value },
        throwsOnRead: made.throwsOnRead,
      };
    },
  },
  {
    id: 'long-string',
    weight: 2,
    doc: 'strings of 65 to 3 million characters in ids, kinds, names, labels, param names, ports and unknown keys',
    make: (ctx) => {
      const { rng } = ctx;
      const { doc, from } = base(ctx);
      const long = rng.pick(['x', 'é', '🌀', 'a1']).repeat(rng.pick([33, 65, 201, 100_000, 1_100_000]));
      const where = rng.int(6);
      const node = doc.nodes[rng.int(doc.nodes.length)];
      if (where === 0) node.id = long;
      else if (where === 1) node.kind = long;
      else if (where === 2) doc[rng.pick(['name', 'output'])] = long;
      else if (where === 3) node.params[`p${long}`] = 1;
      else if (where === 4) doc.edges[rng.int(doc.edges.length)].to.port = `p${long}`;
      else doc[long] = rng.pick(['label', long]);
      return present(rng, doc, `${from}: a ${long.length}-unit string at place ${where}`);
    },
  },
  {
    id: 'deep-nesting',
    weight: 1,
    doc: '10^5 nested arrays or objects in a param value or any other field, as JSON text and as objects',
    make: (ctx) => {
      const { doc, from } = base(ctx);
      const asText = ctx.rng.chance(0.5);
      const objects = ctx.rng.chance(0.3);
      const r = withNesting(ctx.rng, doc, 100_000, objects, asText);
      const note = `${from}: 10^5 nested ${objects ? 'objects' : 'arrays'} at ${r.where}`;
      if (r.text !== undefined)
        return {
          note: `${note} (text)`,
          input: ctx.rng.chance(0.5) ? { type: 'text', text: r.text } : { type: 'bytes', bytes: utf8(r.text) },
          expect: { ok: false },
        };
      return { note: `${note} (object)`, input: { type: 'object', value: r.value }, expect: { ok: false } };
    },
  },
  {
    id: 'many-nodes',
    weight: 1,
    doc: '10^5 nodes (object, 8 MB text), 10^5 empty nodes in a small file, and 5001 nodes',
    make: (ctx) => {
      const r = ctx.rng.int(4);
      if (r === 0)
        return {
          note: '10^5 nodes (object)',
          input: { type: 'object', value: manyNodes(100_000) },
          expect: { ok: false, message: `at most ${LIMITS.nodes} nodes` },
        };
      if (r === 1)
        return {
          note: '10^5 nodes (8 MB text)',
          input: { type: 'text', text: JSON.stringify(manyNodes(100_000)) },
          expect: { ok: false, message: 'larger than 4 MB' },
        };
      if (r === 2) {
        const text = JSON.stringify({ format: 'sdfgraph', version: 1, nodes: [], edges: [], output: 'out' }).replace(
          '"nodes":[]',
          `"nodes":[${'{},'.repeat(99_999)}{}]`,
        );
        return {
          note: '10^5 empty nodes (300 kB bytes)',
          input: { type: 'bytes', bytes: utf8(text) },
          expect: { ok: false, message: `at most ${LIMITS.nodes} nodes` },
        };
      }
      return {
        ...present(ctx.rng, manyNodes(LIMITS.nodes), `${LIMITS.nodes + 1} nodes`),
        expect: { ok: false, message: `at most ${LIMITS.nodes} nodes` },
      };
    },
  },
  {
    id: 'huge-edges',
    weight: 1,
    doc: '10^5 edges, 20001 edges, 20000 dangling edges (capped diagnostics) and thousands of repeated edges',
    make: (ctx) => {
      const r = ctx.rng.int(4);
      if (r === 0)
        return {
          note: '10^5 edges (object)',
          input: { type: 'object', value: manyEdges(100_000, false) },
          expect: { ok: false, message: `at most ${LIMITS.edges} edges` },
        };
      if (r === 1)
        return {
          ...present(ctx.rng, manyEdges(LIMITS.edges - 1, true), `${LIMITS.edges + 1} edges`),
          expect: { ok: false, message: `at most ${LIMITS.edges} edges` },
        };
      if (r === 2)
        return {
          ...present(ctx.rng, manyEdges(LIMITS.edges - 2, true), `${LIMITS.edges - 2} dangling edges`),
          expect: { ok: false, message: 'Only the first' },
        };
      return {
        ...present(
          ctx.rng,
          manyEdges(1000 + ctx.rng.int(4000), false),
          'thousands of repeated edges into the n-ary union',
        ),
        expect: { ok: true },
      };
    },
  },
  {
    id: 'big-graph',
    weight: 1,
    doc: 'valid graphs at the limits: 5000 nodes wide, chains at and past the depth limit, shared subgraphs that multiply',
    make: (ctx) => {
      const { rng } = ctx;
      const r = rng.int(6);
      if (r === 0)
        return {
          ...present(rng, wideUnion(rng, LIMITS.nodes - 2), `${LIMITS.nodes - 2} primitives in one union`),
          expect: { ok: true },
        };
      const kind = rng.pick(['domain.translate', 'mat.material', 'op.smoothUnion', 'value.add'] as const);
      if (r === 1)
        return {
          ...present(rng, chain(LIMITS.depth, kind), `a ${kind} chain ${LIMITS.depth} deep`),
          expect: { ok: true },
        };
      if (r === 2)
        return {
          ...present(
            rng,
            chain(rng.pick([LIMITS.depth + 1, LIMITS.nodes]), kind),
            `a ${kind} chain past the depth limit`,
          ),
          expect: { ok: false, message: 'too deep' },
        };
      if (r === 3)
        return {
          ...present(rng, diamond(rng.pick([16, 24, 200]), true), 'a shared shape needed at 2^n points'),
          expect: { ok: false, message: 'too large' },
        };
      if (r === 4)
        return {
          ...present(rng, diamond(rng.pick([16, 24, 200]), false), 'a shape used twice per level, at one point'),
          expect: { ok: true },
        };
      return {
        ...present(rng, diamond(rng.pick([24, 48, 400]), false, true), 'a value used twice per level'),
        expect: { ok: true },
      };
    },
  },
  {
    id: 'oversize',
    weight: 1,
    doc: 'files just under and over 4 MB: whitespace padding, and 2.2 million "é" (under 4 M characters but over 4 MB)',
    make: (ctx) => {
      const { doc, from } = base(ctx);
      const text = JSON.stringify(doc);
      const r = ctx.rng.int(3);
      if (r === 0)
        return {
          note: `${from}: padded to exactly 4 MB (bytes)`,
          input: { type: 'bytes', bytes: utf8(text + ' '.repeat(4 * MB - text.length)) },
          expect: { ok: true },
        };
      if (r === 1)
        return {
          note: `${from}: padded to 4 MB + 1 byte (text)`,
          input: { type: 'text', text: text + ' '.repeat(4 * MB - text.length + 1) },
          expect: { ok: false, message: 'larger than 4 MB' },
        };
      return {
        note: `${from}: a 2.2-million-"é" label (text)`,
        input: { type: 'text', text: JSON.stringify({ ...doc, name: 'é'.repeat(2_200_000) }) },
        expect: { ok: false, message: 'larger than 4 MB' },
      };
    },
  },
];

const TOTAL_WEIGHT = FAULTS.reduce((s, f) => s + f.weight, 0);

/** Case `index` of a run with `seed`: the first FAULTS.length cases take each class once; later ones are drawn by weight. */
export function fuzzCase(seed: number, index: number, seeds: readonly SeedDocument[]): FuzzCase {
  const rng = Rng.forCase(seed, index);
  let fault = FAULTS[index % FAULTS.length];
  if (index >= FAULTS.length) {
    let w = rng.next() * TOTAL_WEIGHT;
    fault = FAULTS.find((f) => (w -= f.weight) < 0) ?? FAULTS[0];
  }
  return { fault: fault.id, ...fault.make({ rng, seeds, index }) };
}
