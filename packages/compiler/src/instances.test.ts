import { expandInstances, type SceneDocument, type Vec3 } from '@sdfgraph/graph';
import { describe, expect, it } from 'vitest';
import { chainScene } from '../testing/instances.js';
import { glslangErrors, wrapShadertoy } from '../testing/glslang.js';
import { compileGraph, compileProgram } from './compile.js';
import { CATALOG } from './kinds/registry.js';
import { createEvaluator } from './evaluator.js';
import { createSceneField } from './field.js';
import { findHiddenResults } from './hiddenResults.js';

/** The expanded twin of a scene: every instance replaced by a copy of its definition's nodes. */
function twinOf(doc: SceneDocument): SceneDocument {
  return expandInstances(doc, CATALOG);
}

/** Points on a grid through the scene (and a few far away), deterministic. */
function points(): Vec3[] {
  const out: Vec3[] = [];
  for (let x = -2.4; x <= 2.4; x += 0.3)
    for (let y = -0.2; y <= 1.4; y += 0.4) for (let z = -1.6; z <= 1.6; z += 0.4) out.push([x, y, z]);
  out.push([10, 3, -7], [0, 40, 0]);
  return out;
}

describe('instances of definitions', () => {
  const doc = chainScene(8);
  const twin = twinOf(doc);

  it('give the same CPU distances and materials as the expanded twin', () => {
    const a = createEvaluator(doc);
    const b = createEvaluator(twin);
    if (!a.ok || !b.ok) throw new Error('compile failed');
    const fa = createSceneField(doc);
    const fb = createSceneField(twin);
    if (!fa.ok || !fb.ok) throw new Error('field failed');
    let near = 0;
    for (const p of points()) {
      const sa = a.value.sample(p);
      const sb = b.value.sample(p);
      expect(Math.abs(sa.d - sb.d), `${p}`).toBeLessThan(1e-6);
      for (let i = 0; i < sa.material.length; i++) expect(Math.abs(sa.material[i] - sb.material[i])).toBeLessThan(1e-6);
      expect(Math.abs(fa.value.distance(...p) - sb.d)).toBeLessThan(1e-6);
      expect(Math.abs(fb.value.distance(...p) - sb.d)).toBeLessThan(1e-6);
      const m = fa.value.material(...p);
      for (let i = 0; i < m.length; i++) expect(Math.abs(m[i] - sb.material[i])).toBeLessThan(1e-6);
      if (Math.abs(sa.d) < 0.2) near++;
    }
    // The grid passes close to the surfaces, not only far from them.
    expect(near).toBeGreaterThan(20);
    expect(Math.abs(fa.value.lipschitz - fb.value.lipschitz)).toBeLessThan(1e-9);
  });

  it('bound, step and cull the scene as the twin does', () => {
    const a = compileGraph(doc, { target: 'snippet' });
    const b = compileGraph(twin, { target: 'snippet' });
    expect(a.ok && b.ok).toBe(true);
    const pa = a.packUniforms(doc, 0);
    const pb = b.packUniforms(twin, 0);
    expect(pa.stepFactor).toBe(pb.stepFactor);
    expect(pa.sceneBound).toEqual(pb.sceneBound);
    expect(a.bounded).toBe(b.bounded);
    // An instance costs what its nodes cost, so the unions are grouped and bounded as the twin's are
    // (without "pair", whose inner union the twin flattens into the scene's).
    const noPair = structuredClone(doc);
    noPair.nodes = noPair.nodes.filter((n) => n.id !== 'pair');
    noPair.edges = noPair.edges.filter((e) => e.from.node !== 'pair');
    const c = compileGraph(noPair, { target: 'snippet' });
    const d = compileGraph(twinOf(noPair), { target: 'snippet' });
    expect(c.boundVec4Count).toBe(d.boundVec4Count);
    expect([...c.packUniforms(noPair, 0).bounds]).toEqual([...d.packUniforms(twinOf(noPair), 0).bounds]);
    // A body that costs just under a bound test of its own (3.5 primitives): grouped, not tested alone, in both.
    const heavier = structuredClone(noPair);
    const link = heavier.definitions![0].graph!;
    for (const id of ['spin', 'lean']) {
      const into = link.edges.find((e) => e.to.node === 'o')!;
      link.nodes.push({ id, kind: 'domain.rotate', params: { axis: [0, 1, 0], angle: 0 }, position: { x: 0, y: 0 } });
      link.edges.push({ from: into.from, to: { node: id, port: 'shape' } });
      into.from = { node: id, port: 'out' };
    }
    const e = compileGraph(heavier, { target: 'snippet' });
    const f = compileGraph(twinOf(heavier), { target: 'snippet' });
    expect(e.boundVec4Count).toBe(f.boundVec4Count);
    // Culling reaches into the chain: a point near one end evaluates few of the links.
    const ev = createEvaluator(doc);
    if (!ev.ok) throw new Error('compile failed');
    expect(ev.value.primitivesAt([-2, 0.5, 0])).toBeLessThan(8);
  });

  it('pick the instance node of the scene for a hit inside it, and the input node for a hit on its input', () => {
    const ev = createEvaluator(doc);
    if (!ev.ok) throw new Error('compile failed');
    // link3 lies in the xz plane around x = -0.275: a ray down through its wire, not its hole.
    const hit = ev.value.raycast([(3 - 3.5) * 0.55 + 0.22, 3, 0], [0, -1, 0]);
    expect(hit?.node).toBe('link3');
    expect(ev.value.raycast([0.2, 3, -1.45], [0, -1, 0])?.node).toBe('box');
    expect(ev.value.raycast([0, 3, 1.2], [0, -1, 0])?.node).toBe('pair');
  });

  it('emit each definition once: a smaller shader that glslangValidator accepts for every target', () => {
    const a = compileGraph(doc, { target: 'snippet' });
    const b = compileGraph(twin, { target: 'snippet' });
    expect(a.sceneCode.match(/^float sg_def_chainLink\(/gm)).toHaveLength(1);
    expect(a.sceneCode.match(/sg_def_chainLink\(p, /g)?.length).toBeGreaterThanOrEqual(8);
    // 8 links, a capped box and a pair: 13.8 kB against the twin's 16.0 kB when this was written.
    expect(a.sceneCode.length).toBeLessThan(b.sceneCode.length * 0.9);
    for (const r of [a, b])
      for (const t of ['webgl1', 'webgl2', 'shadertoy'] as const) {
        const code = r.assemble(t).code;
        expect(glslangErrors(t === 'shadertoy' ? wrapShadertoy(code) : code), t).toBeNull();
      }
    // Baked: the instances' values are literal arguments, the definitions' inner values literals in the function.
    const baked = compileGraph(doc, { target: 'webgl1', bake: true });
    expect(baked.code).toMatch(/sg_def_chainLink\(p, 0\.2, 0\.0, vec3\(/);
    expect(glslangErrors(baked.code)).toBeNull();
  });

  it('keep instance params as uniforms: a slider changes packed values, never the code', () => {
    const a = compileGraph(doc, { target: 'webgl2' });
    const moved = structuredClone(doc);
    const link = moved.nodes.find((n) => n.id === 'link2')!;
    link.params.length = 0.35;
    link.params.offset = [0.1, 0.9, 0.2];
    const b = compileGraph(moved, { target: 'webgl2' });
    expect(b.code).toBe(a.code);
    const slot = a.slots.find((s) => s.nodeId === 'link2' && s.param === 'length')!;
    expect(b.packUniforms(moved, 0).params[slot.index * 4 + slot.component]).toBeCloseTo(0.35, 6);
    expect(a.packUniforms(doc, 0).params[slot.index * 4 + slot.component]).toBeCloseTo(0.24, 6);
    // A value inside a definition is a uniform too, tagged with its definition.
    const inner = a.slots.find((s) => s.definition === 'chainLink' && s.nodeId === 'link' && s.param === 'majorRadius');
    expect(inner).toMatchObject({ type: 'float' });
  });

  it('report a problem inside a definition at the definition node path', () => {
    const bad = structuredClone(doc);
    const def = bad.definitions![0];
    if (!def.graph) throw new Error('graph definition expected');
    def.graph.edges = def.graph.edges.filter((e) => !(e.to.node === 'rot' && e.to.port === 'shape'));
    const r = compileProgram(bad, { target: 'snippet' }).result;
    const warning = r.diagnostics.find((d) => d.code === 'unconnected-input');
    expect(warning).toMatchObject({ path: 'definitions[0].graph.nodes[5]', nodeId: 'rot' });
  });

  it('refuse a GLSL definition it cannot compile with a diagnostic at its code, not a crash', () => {
    const glsl: SceneDocument = {
      format: 'sdfgraph',
      version: 2,
      nodes: [
        { id: 'b', kind: 'def.blob', params: {}, position: { x: 0, y: 0 } },
        { id: 'out', kind: 'scene.output', params: {}, position: { x: 0, y: 0 } },
      ],
      edges: [{ from: { node: 'b', port: 'out' }, to: { node: 'out', port: 'shape' } }],
      output: 'out',
      definitions: [
        {
          id: 'blob',
          name: 'Blob',
          params: [],
          shapes: [],
          glsl: { code: 'float f(vec3 p) { return length(p) - ; }' },
        },
      ],
    };
    const r = compileGraph(glsl, { target: 'webgl2' });
    expect(r.ok).toBe(false);
    expect(r.diagnostics[0].path).toBe('definitions[0].glsl.code');
  });

  it('find hidden results inside instances, each instance with its own values, as in the twin', () => {
    const node = (id: string, kind: string, params: SceneDocument['nodes'][number]['params'] = {}) => ({
      id,
      kind,
      params,
      position: { x: 0, y: 0 },
    });
    const edge = (from: string, to: string, port: string) => ({
      from: { node: from, port: 'out' },
      to: { node: to, port },
    });
    const hollow: SceneDocument = {
      format: 'sdfgraph',
      version: 2,
      nodes: [
        node('small', 'def.hollow', { r: 0.3 }),
        node('big', 'def.hollow', { r: 2 }),
        node('at', 'domain.translate', { offset: [3, 0, 0] }),
        node('u', 'op.unionN'),
        node('out', 'scene.output'),
      ],
      edges: [
        edge('small', 'u', 'shapes'),
        edge('big', 'at', 'shape'),
        edge('at', 'u', 'shapes'),
        edge('u', 'out', 'shape'),
      ],
      output: 'out',
      definitions: [
        {
          id: 'hollow',
          name: 'Hollow box',
          params: [{ name: 'r', type: 'float', default: 0.3, min: 0, max: 3 }],
          shapes: [],
          graph: {
            nodes: [
              node('r', 'def.param', { name: 'r' }),
              node('box', 'sdf.box', { size: [0.5, 0.5, 0.5] }),
              node('ball', 'sdf.sphere', { radius: 1 }),
              node('cut', 'op.subtraction'),
              node('o', 'def.output'),
            ],
            edges: [
              edge('r', 'ball', 'radius'),
              edge('box', 'cut', 'a'),
              edge('ball', 'cut', 'b'),
              edge('cut', 'o', 'shape'),
            ],
            output: 'o',
          },
        },
      ],
    };
    const found = findHiddenResults(hollow);
    expect(found.map((f) => [f.kind, f.node])).toEqual([
      ['hiddenCut', 'small'],
      ['removesAll', 'big'],
    ]);
    expect(found[0].message).toMatch(/^Inside "Hollow box": /);
    expect(findHiddenResults(twinOf(hollow)).map((f) => f.kind)).toEqual(['hiddenCut', 'removesAll']);
  });

  it('refuse a GLSL definition fed, inside another definition, by what depends on that definition', () => {
    const inner = structuredClone(doc);
    inner.definitions!.push({
      id: 'shell',
      name: 'Shell',
      params: [],
      shapes: ['a'],
      glsl: { code: 'float f(vec3 p) {\n  return abs(a(p)) - 0.02;\n}' },
    });
    const pair = inner.definitions!.find((d) => d.id === 'pair')!;
    pair.graph!.nodes.push({ id: 'shell', kind: 'def.shell', params: {}, position: { x: 0, y: 0 } });
    pair.graph!.edges.push(
      { from: { node: 'l2', port: 'out' }, to: { node: 'shell', port: 'a' } },
      { from: { node: 'shell', port: 'out' }, to: { node: 'u', port: 'shapes' } },
    );
    const r = compileGraph(inner, { target: 'snippet' });
    expect(r.ok).toBe(false);
    expect(r.diagnostics).toMatchObject([
      {
        code: 'unsupported-instance',
        nodeId: 'shell',
        path: `definitions[2].graph.nodes[${pair.graph!.nodes.length - 1}]`,
      },
    ]);
  });
});
