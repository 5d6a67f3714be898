import { describe, expect, it } from 'vitest';
import { parseDocument, serializeDocument } from '../format.js';
import { LIMITS } from '../limits.js';
import { testCatalog } from '../testing.js';
import type { Diagnostic, SceneDocument } from '../types.js';
import { validateGraph } from '../validate.js';
import { definitionOrder } from './order.js';
import { blobDefinition, blobScene, edge, node, usingDefinition } from './testing.js';
import type { Definition } from './types.js';

const catalog = testCatalog();
const errorsOf = (doc: unknown): Diagnostic[] => {
  const r = validateGraph(doc, catalog);
  return r.ok ? [] : r.errors;
};
/** blobScene with the definition's graph changed by `edit`. */
const withBlob = (edit: (def: ReturnType<typeof blobDefinition>) => void): SceneDocument => {
  const def = blobDefinition();
  edit(def);
  return blobScene([def]);
};

describe('validateGraph with definitions', () => {
  it('accepts a scene with an instance, and checks instance params against the definition', () => {
    expect(errorsOf(blobScene())).toEqual([]);
    const doc = blobScene();
    doc.nodes[2].params = { radius: 5 };
    expect(errorsOf(doc)).toEqual([
      {
        severity: 'error',
        code: 'bad-param',
        path: 'nodes[2].params.radius',
        nodeId: 'b1',
        message: 'Node "b1" (Blob): param "radius" must be between 0.1 and 2 (got 5).',
      },
    ]);
    doc.nodes[2].params = {};
    expect(errorsOf(doc).map((d) => d.message)).toEqual(['Node "b1" (Blob) is missing param "radius".']);
  });

  it('reports problems inside a definition at their path, naming the definition', () => {
    const [e] = errorsOf(withBlob((def) => (def.graph.nodes[1].params.radius = 500)));
    expect(e).toEqual({
      severity: 'error',
      code: 'bad-param',
      path: 'definitions[0].graph.nodes[1].params.radius',
      nodeId: 's',
      definition: 'blob',
      message: 'Definition "blob": Node "s" (Sphere): param "radius" must be between 0.001 and 100 (got 500).',
    });
    const [schema] = errorsOf(withBlob((def) => (def.graph.nodes[1].position = { x: 'a' as never, y: 0 })));
    expect(schema).toMatchObject({
      code: 'schema',
      path: 'definitions[0].graph.nodes[1].position.x',
      nodeId: 's',
      definition: 'blob',
    });
  });

  it('types def.param by the param it names, and checks the name', () => {
    const [mismatch] = errorsOf(withBlob((def) => (def.graph.edges[0] = edge('r', 'u', 'a'))));
    expect(mismatch.message).toBe(
      'Definition "blob": Cannot connect Param "r" (float) to input "a" of Union "u" (sdf).',
    );
    const [name] = errorsOf(withBlob((def) => (def.graph.nodes[0].params.name = 'size')));
    expect(name).toMatchObject({ path: 'definitions[0].graph.nodes[0].params.name' });
    expect(name.message).toBe('Definition "blob": Node "r" (Param): param "name" must be one of "radius".');
  });

  it('explains kinds that are wrong for where they stand', () => {
    const top = blobScene();
    top.nodes.push(node('p', 'def.param', { name: 'radius' }), node('x', 'def.nope'));
    expect(errorsOf(top).map((d) => `${d.code} ${d.path}: ${d.message}`)).toEqual([
      `unknown-kind nodes[4].kind: Node "p" has kind "def.param", which exists only inside a definition's graph.`,
      'unknown-definition nodes[5].kind: Node "x" is an instance of definition "nope", which this document does not define.',
    ]);
    const inner = withBlob((def) => {
      def.shapes = [];
      def.graph.nodes.push(node('so', 'scene.output'));
    });
    expect(errorsOf(inner).map((d) => d.message)).toEqual([
      'Definition "blob": Node "a" is a Shape Input node, but the definition declares no shapes.',
      'Definition "blob": Node "so" is a Scene Output node, which a definition\'s graph cannot hold (it ends in a Definition Output node).',
      'Node "b1" (Blob) has no input port "a".',
    ]);
    const output = withBlob((def) => (def.graph.output = 's'));
    expect(errorsOf(output).map((d) => `${d.path}: ${d.message}`)).toEqual([
      'definitions[0].graph.output: Definition "blob": The output node "s" must be a Definition Output node.',
    ]);
  });

  it('refuses a definition that uses itself, naming the cycle', () => {
    const doc = blobScene([
      blobDefinition(),
      usingDefinition('a', ['b']),
      usingDefinition('b', ['c', 'a']),
      usingDefinition('c', []),
    ]);
    expect(errorsOf(doc)).toEqual([
      {
        severity: 'error',
        code: 'definition-cycle',
        path: 'definitions[1]',
        definition: 'a',
        message: 'Definition "a" uses itself: a -> b -> a.',
      },
    ]);
    expect(errorsOf(blobScene([blobDefinition(), usingDefinition('self', ['self'])]))[0].message).toBe(
      'Definition "self" uses itself: self -> self.',
    );
  });

  it('orders definitions so each follows those it uses', () => {
    const defs = [
      usingDefinition('top', ['mid', 'leaf']),
      usingDefinition('mid', ['leaf']),
      usingDefinition('leaf', []),
    ];
    expect(definitionOrder({ definitions: defs })).toEqual({ ok: true, order: ['leaf', 'mid', 'top'] });
    expect(definitionOrder({})).toEqual({ ok: true, order: [] });
  });

  it('checks params and shapes of a definition', () => {
    const doc = withBlob((def) => {
      def.params.push(
        { name: 'a', type: 'float', default: 0 },
        { name: 'w', type: 'float', default: 3, min: 2, max: 1 },
        { name: 'tint', type: 'color', default: [1, 2, 0] },
      );
    });
    doc.nodes[2].params = { radius: 0.5, a: 0, w: 1, tint: [1, 1, 0] };
    expect(errorsOf(doc).map((d) => `${d.path}: ${d.message}`)).toEqual([
      'definitions[0].params[1].name: Definition "blob": the name "a" is used by more than one param or shape.',
      'definitions[0].params[2]: Definition "blob": param "w" has min 2 greater than max 1.',
      'definitions[0].params[3].default: Definition "blob": the default of param "tint" must have every component between 0 and 1.',
      // The instance's param takes the broken range as its own.
      'nodes[2].params.w: Node "b1" (Blob): param "w" must be between 2 and 1 (got 1).',
    ]);
  });

  it('refuses duplicate and reserved ids, and a definition with both bodies or neither', () => {
    const both = { ...blobDefinition(), glsl: { code: 'float f(vec3 p) { return 1.0; }' } } as unknown as Definition;
    const neither = { ...blobDefinition(), id: 'empty', graph: undefined } as unknown as Definition;
    const schema = errorsOf(blobScene([both, neither]));
    expect(schema.map((d) => `${d.path}: ${d.message}`)).toEqual([
      'definitions[0]: definitions[0] must have exactly one of "graph" or "glsl".',
      'definitions[1]: definitions[1] must have exactly one of "graph" or "glsl".',
    ]);
    const ids = errorsOf(blobScene([blobDefinition(), blobDefinition(), { ...usingDefinition('output', []) }]));
    expect(ids.map((d) => `${d.path}: ${d.message}`)).toEqual([
      'definitions[1].id: Definition id "blob" is used by more than one definition.',
      'definitions[2].id: Definition id "output" is reserved: "def.output" is a built-in kind of definition graphs.',
    ]);
  });
});

describe('limits on definitions', () => {
  const glsl = (code: string, lipschitz?: number): Definition => ({
    id: 'g',
    name: 'G',
    params: [],
    shapes: [],
    glsl: { code, ...(lipschitz !== undefined ? { lipschitz } : {}) },
  });
  const messages = (doc: unknown) => errorsOf(doc).map((d) => `${d.path}: ${d.message}`);

  it('bounds glsl code and its Lipschitz bound', () => {
    expect(messages(blobScene([blobDefinition(), glsl('x'.repeat(LIMITS.glslCodeLength), 1000)]))).toEqual([]);
    expect(messages(blobScene([blobDefinition(), glsl('x'.repeat(LIMITS.glslCodeLength + 1), 0)]))).toEqual([
      'definitions[1].glsl.code: definitions[1].glsl.code must be at most 20000 characters.',
      'definitions[1].glsl.lipschitz: definitions[1].glsl.lipschitz must be greater than 0 and at most 1000.',
    ]);
    expect(messages(blobScene([blobDefinition(), glsl('', 1000.5)]))).toEqual([
      'definitions[1].glsl.lipschitz: definitions[1].glsl.lipschitz must be greater than 0 and at most 1000.',
    ]);
  });

  it('allows 200 definitions, and counts the nodes of all graphs together', () => {
    const many = Array.from({ length: LIMITS.definitions + 1 }, (_, i) => usingDefinition(`d${i}`, []));
    expect(messages(blobScene([blobDefinition(), ...many.slice(0, LIMITS.definitions - 1)]))).toEqual([]);
    expect(messages(blobScene([blobDefinition(), ...many.slice(0, LIMITS.definitions)]))).toEqual([
      'definitions: definitions may hold at most 200 definitions.',
    ]);
    const big = usingDefinition('big', []);
    for (let i = 0; i < LIMITS.nodes - 5; i++) big.graph.nodes.push(node(`n${i}`, 'sdf.sphere', { radius: 1 }));
    expect(messages(blobScene([blobDefinition(), big]))).toEqual([
      'definitions: The scene and its definitions hold 5007 nodes together; at most 5000 are allowed.',
    ]);
  });

  it('refuses nesting that expands past the limit, and chains too deep once instances are counted', () => {
    // Ten instances of ten instances ... of ten spheres (and a union and an output at each level).
    const levels = [usingDefinition('l0', Array(10).fill('s'))];
    levels[0].graph.nodes.splice(
      0,
      10,
      ...Array.from({ length: 10 }, (_, i) => node(`i${i}`, 'sdf.sphere', { radius: 1 })),
    );
    for (let k = 1; k < 6; k++) levels.push(usingDefinition(`l${k}`, Array(10).fill(`l${k - 1}`)));
    const [e] = errorsOf(blobScene([blobDefinition(), ...levels]));
    expect(e.message).toBe(
      'Definition "l4" expands to 122222 nodes once the instances in it are replaced by their definitions\' nodes; at most 100000 are allowed.',
    );
    const chain = usingDefinition('chain', []);
    const ids = Array.from({ length: 300 }, (_, i) => `c${i}`);
    chain.graph.nodes = [
      node('a', 'def.shape', { name: 'a' }),
      ...ids.map((id) => node(id, 'op.unionN')),
      node('o', 'def.output'),
    ];
    chain.graph.edges = [
      edge('a', 'c0', 'shapes'),
      ...ids.slice(1).map((id, i) => edge(ids[i], id, 'shapes')),
      edge('c299', 'o', 'shape'),
    ];
    chain.shapes = ['a'];
    const doc = blobScene([blobDefinition(), chain]);
    // One instance: box (1) + the chain's 302 nodes; two in a row: 605.
    doc.nodes.push(node('k1', 'def.chain'));
    doc.edges.push(edge('box', 'k1', 'a'));
    expect(messages(doc)).toEqual([]);
    doc.nodes.push(node('k2', 'def.chain'));
    doc.edges.push(edge('k1', 'k2', 'a'));
    expect(messages(doc)).toEqual([
      'nodes[5]: The graph is too deep: node "k2" ends a chain of 605 connected nodes (counting the nodes inside instances), and at most 500 are allowed.',
    ]);
  });

  it('parses a valid file with 200 definitions of 64 params, and refuses a hostile one before JSON.parse', () => {
    const params = Array.from({ length: LIMITS.paramsPerNode }, (_, i) => ({
      name: `p${i}`,
      type: 'vec3' as const,
      default: [0, 0, 0] as [number, number, number],
    }));
    const defs = Array.from({ length: LIMITS.definitions }, (_, i) => ({ ...usingDefinition(`d${i}`, []), params }));
    const text = serializeDocument(blobScene(defs.slice(0, 199).concat([blobDefinition()])));
    const r = parseDocument(text, catalog);
    expect(r.ok && r.value.definitions?.length).toBe(200);
    const small = serializeDocument(blobScene());
    const hostile = small.replace('"definitions": [', `"definitions": [${'{},'.repeat(1_000_000)}`);
    const refused = parseDocument(hostile, catalog);
    expect(!refused.ok && refused.errors[0].code).toBe('too-complex');
  });
});
