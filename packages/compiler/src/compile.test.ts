import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { validateGraph, type SceneDocument } from '@sdfgraph/graph';
import { compileGraph } from './compile.js';
import { CATALOG, getKind } from './kinds/registry.js';
import { sampleDocument } from './sample.js';
import { documentArb, paramArb } from '../testing/arbitraries.js';
import { glslangErrors, wrapScene } from '../testing/glslang.js';

describe('compileGraph properties', () => {
  it('random valid graphs compile, deterministically, to GLSL that glslangValidator accepts', () => {
    fc.assert(
      fc.property(documentArb, (doc) => {
        expect(validateGraph(doc, CATALOG).ok).toBe(true);
        const a = compileGraph(doc, { target: 'snippet' });
        const b = compileGraph(structuredClone(doc), { target: 'snippet' });
        expect(a.ok).toBe(true);
        expect(b.sceneCode).toBe(a.sceneCode);
        expect(glslangErrors(wrapScene(a.sceneCode, '100'))).toBeNull();
        expect(glslangErrors(wrapScene(a.sceneCode, '300'))).toBeNull();
      }),
      { numRuns: 40, seed: 4242 },
    );
  });

  it('changing a param value never changes the shader text', () => {
    fc.assert(
      fc.property(documentArb, fc.nat(), fc.nat(), (doc, pick, seed) => {
        const candidates = doc.nodes.flatMap((n) => (getKind(n.kind)?.params ?? []).map((p) => ({ n, p })));
        fc.pre(candidates.length > 0);
        const { n, p } = candidates[pick % candidates.length];
        const value = fc.sample(paramArb(p), { numRuns: 1, seed })[0];
        const changed: SceneDocument = {
          ...doc,
          nodes: doc.nodes.map((m) => (m === n ? { ...m, params: { ...m.params, [p.name]: value } } : m)),
        };
        for (const target of ['snippet', 'webgl2', 'webgl1'] as const) {
          expect(compileGraph(changed, { target }).code).toBe(compileGraph(doc, { target }).code);
        }
      }),
      { numRuns: 60, seed: 99 },
    );
  });

  it('random and mutated documents are either valid or rejected with diagnostics, never an exception', () => {
    const json = fc.jsonValue({ maxDepth: 4 });
    const mutated = documentArb.chain((doc) =>
      fc.tuple(fc.constant(doc), fc.nat(), json).map(([d, i, v]) => {
        const copy = structuredClone(d) as unknown as Record<string, unknown>;
        // eslint-disable-next-line @typescript-eslint/no-explicit-any -- each mutation writes anywhere in an untyped copy
        const paths: ((c: Record<string, any>) => void)[] = [
          (c) => (c.nodes[i % c.nodes.length].kind = v),
          (c) => (c.nodes[i % c.nodes.length].params = v),
          (c) => (c.edges[i % c.edges.length].to.port = v),
          (c) =>
            c.edges.push({
              from: { node: c.nodes[i % c.nodes.length].id, port: 'out' },
              to: { node: c.nodes[i % c.nodes.length].id, port: 'shape' },
            }),
          (c) => (c.output = v),
          (c) => delete c.nodes[i % c.nodes.length].params,
          (c) => (c.nodes[i % c.nodes.length].id = c.nodes[(i + 1) % c.nodes.length].id),
        ];
        paths[i % paths.length](copy);
        return copy;
      }),
    );
    fc.assert(
      fc.property(fc.oneof(json, mutated), (input) => {
        const r = compileGraph(input, { target: 'webgl2' });
        if (!r.ok) expect(r.diagnostics.length).toBeGreaterThan(0);
        else expect(r.code.length).toBeGreaterThan(0);
      }),
      { numRuns: 300, seed: 7 },
    );
  });
});

describe('emission', () => {
  it('emits only the library functions a scene uses', () => {
    const r = compileGraph(sampleDocument('sdf.sphere'), { target: 'snippet' });
    expect(r.libraryFunctions).toEqual(['sdSphere']);
    expect(r.sceneCode).not.toContain('sdBox');
  });

  it('never puts user text into GLSL', () => {
    const doc = sampleDocument('op.smoothUnion');
    doc.name = '*/ void main() {} /*';
    doc.nodes[0].label = '"; discard; //';
    const r = compileGraph(doc, { target: 'webgl2' });
    expect(r.code).not.toContain('discard; //');
    expect(r.code).not.toContain('void main() {} /*');
  });

  it('shares a node used twice at the same point and culls large unions with bounds', () => {
    const doc = sampleDocument('op.unionN');
    const r = compileGraph(doc, { target: 'snippet' });
    expect(r.ok).toBe(true);
    const calls = (r.sceneCode.match(/sdSphere\(/g) ?? []).length;
    // two spheres, each evaluated once in sdScene and once in sceneMaterial, plus the library definition
    expect(calls).toBe(5);
  });
});

describe('lazy culling', () => {
  /** Eight spheres in a row under a union, as nodes and edges; `wrap` puts the union under other nodes. */
  const row = (
    wrap: (union: string) => { nodes: SceneDocument['nodes']; edges: SceneDocument['edges']; top: string },
  ): SceneDocument => {
    const nodes: SceneDocument['nodes'] = [{ id: 'all', kind: 'op.unionN', params: {}, position: { x: 0, y: 0 } }];
    const edges: SceneDocument['edges'] = [];
    for (let i = 0; i < 8; i++) {
      nodes.push(
        { id: `s${i}`, kind: 'sdf.sphere', params: { radius: 0.3 }, position: { x: 0, y: 0 } },
        { id: `t${i}`, kind: 'domain.translate', params: { offset: [i, 0, 0] }, position: { x: 0, y: 0 } },
      );
      edges.push(
        { from: { node: `s${i}`, port: 'out' }, to: { node: `t${i}`, port: 'shape' } },
        { from: { node: `t${i}`, port: 'out' }, to: { node: 'all', port: 'shapes' } },
      );
    }
    const outer = wrap('all');
    nodes.push(...outer.nodes, { id: 'out', kind: 'scene.output', params: {}, position: { x: 0, y: 0 } });
    edges.push(...outer.edges, { from: { node: outer.top, port: 'out' }, to: { node: 'out', port: 'shape' } });
    return { format: 'sdfgraph', version: 1, nodes, edges, output: 'out' };
  };
  const body = (code: string, header: string) => {
    const from = code.slice(code.indexOf(header));
    return from.slice(0, from.indexOf('\n}'));
  };

  it('is written in the distance of an outer union, never in its material or under a subtraction', () => {
    const outer = compileGraph(
      row((u) => ({ nodes: [], edges: [], top: u })),
      { target: 'snippet' },
    );
    expect(outer.ok).toBe(true);
    // Two groups of four, each a rounded box (its size in the second vec4), picked nearest first.
    expect(body(outer.sceneCode, 'float sdScene(vec3 p) {')).toMatch(
      /if \(sg_n\d+ > sg_lazyFloor && sg_n\d+ > sg_lazy \* sg_B\[\d+\]\.w\) sg_d\d+ = min\(sg_d\d+, sg_n\d+\); else \{/,
    );
    expect(body(outer.sceneCode, 'float sdScene(vec3 p) {')).toContain('sdBox(p - sg_B[');
    expect(body(outer.sceneCode, 'vec4 sceneMaterial(vec3 p) {')).not.toContain('sg_lazy');
    // Off unless a template turns it on: the snippet alone computes exact distances.
    expect(outer.sceneCode).toContain('float sg_lazy = 1e20;');
    const cut = compileGraph(
      row((u) => ({
        nodes: [
          { id: 'big', kind: 'sdf.sphere', params: { radius: 5 }, position: { x: 0, y: 0 } },
          { id: 'cut', kind: 'op.subtraction', params: {}, position: { x: 0, y: 0 } },
        ],
        edges: [
          { from: { node: 'big', port: 'out' }, to: { node: 'cut', port: 'a' } },
          { from: { node: u, port: 'out' }, to: { node: 'cut', port: 'b' } },
        ],
        top: 'cut',
      })),
      { target: 'snippet' },
    );
    expect(cut.ok).toBe(true);
    // The union is culled (a loop over its groups) but not lazily: its distance is negated.
    expect(body(cut.sceneCode, 'float sdScene(vec3 p) {')).toContain('sdBox(p - sg_B[');
    expect(body(cut.sceneCode, 'float sdScene(vec3 p) {')).not.toContain('sg_lazy');
  });
});

describe('ground split', () => {
  const doc: SceneDocument = {
    format: 'sdfgraph',
    version: 1,
    nodes: [
      { id: 'ground', kind: 'sdf.plane', params: { normal: [0, 0.5, 0], offset: -0.5 }, position: { x: 0, y: 0 } },
      { id: 'ball', kind: 'sdf.sphere', params: { radius: 0.75 }, position: { x: 0, y: 100 } },
      { id: 'up', kind: 'domain.translate', params: { offset: [1, 1, 0] }, position: { x: 200, y: 100 } },
      { id: 'all', kind: 'op.unionN', params: {}, position: { x: 400, y: 0 } },
      { id: 'out', kind: 'scene.output', params: {}, position: { x: 600, y: 0 } },
    ],
    edges: [
      { from: { node: 'ball', port: 'out' }, to: { node: 'up', port: 'shape' } },
      { from: { node: 'ground', port: 'out' }, to: { node: 'all', port: 'shapes' } },
      { from: { node: 'up', port: 'out' }, to: { node: 'all', port: 'shapes' } },
      { from: { node: 'all', port: 'out' }, to: { node: 'out', port: 'shape' } },
    ],
    output: 'out',
  };

  it('splits a plane child of the root union off: sdObjects without it, sceneGround with its unit normal and offset', () => {
    const r = compileGraph(doc, { target: 'snippet' });
    expect(r.ok).toBe(true);
    expect(r.sceneCode).toContain('#define SG_GROUND');
    const objects = r.sceneCode.slice(r.sceneCode.indexOf('float sdObjects(vec3 p) {'));
    expect(objects.slice(0, objects.indexOf('\n}'))).not.toContain('sdPlane');
    expect(r.sceneCode).toMatch(
      /vec4 sceneGround\(\) \{\n {2}return vec4\(normalize\(sg_P\[\d+\]\.xyz\), sg_P\[\d+\]\.\w\);\n\}/,
    );
    // sdGroundPlane is the plane alone, with the very expression sdScene takes its minimum over (the
    // march samples min(sdObjects, sdGroundPlane) for sdScene: the same value).
    const plane =
      /float sdGroundPlane\(vec3 p\) \{\n {2}float sg_d\d+ = (sdPlane\(p, [^;]*\));\n {2}return sg_d\d+;\n\}/.exec(
        r.sceneCode,
      );
    expect(plane).not.toBeNull();
    const scene = r.sceneCode.slice(r.sceneCode.indexOf('float sdScene(vec3 p) {'));
    expect(scene.slice(0, scene.indexOf('\n}'))).toContain(plane![1]);
    // The sphere bounds the objects: the plane is met by ray intersection.
    expect(r.bounded).toBe(true);
    const bound = r.packUniforms(doc, 0).sceneBound!;
    expect(bound.slice(0, 3)).toEqual([1, 1, 0]);
    expect(bound[3]).toBeGreaterThanOrEqual(0.75);
    expect(bound[3]).toBeLessThan(0.8);
    for (const version of ['100', '300'] as const) expect(glslangErrors(wrapScene(r.sceneCode, version))).toBeNull();
    for (const target of ['webgl1', 'webgl2'] as const)
      expect(glslangErrors(compileGraph(doc, { target }).code)).toBeNull();
  });

  it('leaves scenes without a plane child of the root union alone', () => {
    const alone = compileGraph(
      { ...doc, edges: doc.edges.filter((e) => e.from.node !== 'ground') },
      { target: 'snippet' },
    );
    expect(alone.sceneCode).not.toContain('SG_GROUND');
    expect(alone.sceneCode).not.toContain('sdObjects');
  });
});
