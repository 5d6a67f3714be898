import { locations, setAt, type Doc } from './mutate.js';
import type { Rng } from './random.js';

/*
 * Values that no JSON file holds but code can hand to loadDocument or compileGraph (the editor does):
 * the validator must treat them as data, never trust their prototype, and never loop on them.
 */

class Shape {
  radius = 1;
}

const throwingGetter = (target: object, key: string) =>
  Object.defineProperty(target, key, {
    enumerable: true,
    get() {
      throw new Error(`reading "${key}" is not allowed`);
    },
  });

const throwingProxy = () =>
  new Proxy(
    {},
    {
      get() {
        throw new Error('proxy get');
      },
      ownKeys() {
        return ['format'];
      },
      getOwnPropertyDescriptor() {
        return { enumerable: true, configurable: true, value: 1 };
      },
    },
  );

/** Odd values for one place in a document. */
const ODD: readonly [string, () => unknown][] = [
  ['undefined', () => undefined],
  // eslint-disable-next-line no-sparse-arrays -- the hole is the hostile value under test
  ['a sparse array', () => [1, , 3]],
  ['an array of length 10^9 with no elements', () => new Array(1e9)],
  ['a Date', () => new Date(0)],
  ['a Map', () => new Map([['x', 1]])],
  ['a Set', () => new Set([1])],
  ['a RegExp', () => /x/],
  ['a class instance', () => new Shape()],
  ['a function', () => () => 1],
  ['a symbol', () => Symbol('x')],
  ['a bigint', () => 10n],
  ['a Number object', () => new Number(1)],
  ['a String object', () => new String('sdf.sphere')],
  ['a Float32Array', () => new Float32Array([1, 2, 3])],
  ['-0', () => -0],
];

/** A document with one JS-only value in it; `throwsOnRead` when reading it throws by design. */
export function jsOnlyValue(rng: Rng, doc: Doc): { note: string; value: unknown; throwsOnRead?: boolean } {
  const paths = locations(doc);
  const objectPaths = paths.filter((p) => {
    const v = p.reduce<unknown>((o, k) => (o as Record<string | number, unknown>)[k], doc);
    return v !== null && typeof v === 'object' && !Array.isArray(v);
  });
  const r = rng.int(9);
  if (r <= 2) {
    const [what, make] = rng.pick(ODD);
    const path = rng.pick(paths);
    setAt(doc, path, make());
    return { note: `${what} at ${path.join('.')}`, value: doc };
  }
  if (r === 3) {
    const path = rng.pick(objectPaths);
    const v = path.reduce<unknown>((o, k) => (o as Record<string | number, unknown>)[k], doc);
    setAt(doc, path, Object.assign(Object.create(null), v));
    return { note: `a null-prototype object at ${path.join('.')}`, value: doc };
  }
  if (r === 4) {
    const freeze = (v: unknown): void => {
      if (v === null || typeof v !== 'object') return;
      Object.values(v).forEach(freeze);
      Object.freeze(v);
    };
    freeze(doc);
    return { note: 'the whole document frozen', value: doc };
  }
  if (r === 5) {
    const a = rng.pick(doc.nodes);
    const twin = doc.nodes.find((n) => n !== a && n.kind === a.kind);
    if (twin && rng.chance(0.5)) {
      twin.params = a.params;
      return { note: `nodes ${a.id} and ${twin.id} share one params object`, value: doc };
    }
    doc.nodes.push(a);
    return { note: `node ${a.id} is the same object twice`, value: doc };
  }
  if (r === 6) {
    const path = rng.pick(objectPaths.length > 0 ? objectPaths : [[]]);
    const target = path.reduce<unknown>((o, k) => (o as Record<string | number, unknown>)[k], doc) as Record<
      string,
      unknown
    >;
    const loop = rng.pick<[string, unknown]>([
      ['the document', doc],
      ['itself', target],
      ['the node list', doc.nodes],
    ]);
    target[rng.pick(['self', 'label', 'params', 'extra'])] = loop[1];
    return { note: `a reference back to ${loop[0]} at ${path.join('.') || '(document)'}`, value: doc };
  }
  if (r === 7) {
    const path = rng.pick([[], ...objectPaths]);
    const target = path.reduce<unknown>((o, k) => (o as Record<string | number, unknown>)[k], doc) as Record<
      string,
      unknown
    >;
    const key = rng.pick([...Object.keys(target), 'extra']);
    throwingGetter(target, key);
    return { note: `a throwing getter for ${[...path, key].join('.')}`, value: doc, throwsOnRead: true };
  }
  const path = rng.pick(paths);
  setAt(doc, path, throwingProxy());
  if (rng.chance(0.3)) return { note: 'the document is a throwing proxy', value: throwingProxy(), throwsOnRead: true };
  return { note: `a throwing proxy at ${path.join('.')}`, value: doc, throwsOnRead: true };
}
