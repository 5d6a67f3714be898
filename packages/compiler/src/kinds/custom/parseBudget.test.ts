import { LIMITS, type GlslDefinition, type SceneDocument } from '@sdfgraph/graph';
import { MAX_CODE_LENGTH } from '@sdfgraph/glsl';
import { beforeEach, describe, expect, it, vi } from 'vitest';
import { compileGraph } from '../../compile.js';

// Counts the GLSL parser's calls: what opening a file costs is how much code reaches it.
const parses = vi.hoisted(() => ({ count: 0 }));
vi.mock('@shaderfrog/glsl-parser/index.js', async (importOriginal) => {
  const real = await importOriginal<typeof import('@shaderfrog/glsl-parser/index.js')>();
  return {
    ...real,
    parse: (...args: Parameters<typeof real.parse>) => {
      parses.count++;
      return real.parse(...args);
    },
  };
});

/** A valid body of exactly `length` characters, distinct per index so the checker's cache cannot answer it. */
function body(index: number, length: number): string {
  const head = `float f(vec3 p) {\n  return length(p) - ${index + 1}.0;\n}\n`;
  return head + `//${'x'.repeat(length - head.length - 2)}`;
}

const definition = (i: number, length: number): GlslDefinition => ({
  id: `g${i}`,
  name: `G${i}`,
  params: [],
  shapes: [],
  glsl: { code: body(i, length) },
});

/** `count` GLSL definitions of `length` characters, each drawn once, in a chain of unions. */
function scene(count: number, length: number, seed: number): SceneDocument {
  const at = { x: 0, y: 0 };
  const ids = Array.from({ length: count }, (_, i) => seed + i);
  const unions = ids.slice(1).map((id, i) => ({
    node: { id: `u${id}`, kind: 'op.union', params: {}, position: at },
    edges: [
      { from: { node: i === 0 ? `a${seed}` : `u${id - 1}`, port: 'out' }, to: { node: `u${id}`, port: 'a' } },
      { from: { node: `a${id}`, port: 'out' }, to: { node: `u${id}`, port: 'b' } },
    ],
  }));
  const last = count === 1 ? `a${seed}` : `u${seed + count - 1}`;
  return {
    format: 'sdfgraph',
    version: 2,
    nodes: [
      ...ids.map((id) => ({ id: `a${id}`, kind: `def.g${id}`, params: {}, position: at })),
      ...unions.map((u) => u.node),
      { id: 'out', kind: 'scene.output', params: {}, position: at },
    ],
    edges: [
      ...unions.flatMap((u) => u.edges),
      { from: { node: last, port: 'out' }, to: { node: 'out', port: 'shape' } },
    ],
    output: 'out',
    camera: { eye: [0, 1, 4], target: [0, 0, 0], fov: 45 },
    definitions: ids.map((id) => definition(id, length)),
  };
}

describe('what a file makes the GLSL parser read', () => {
  beforeEach(() => (parses.count = 0));

  it('agrees with the checker on which bodies are parsed', () => {
    expect(LIMITS.glslParsedLength).toBe(MAX_CODE_LENGTH);
  });

  it('parses every body of a file within the document-wide limit', () => {
    const r = compileGraph(scene(3, 200, 0));
    expect(r.ok, JSON.stringify(r.diagnostics)).toBe(true);
    expect(parses.count).toBe(3);
  });

  it('refuses a file with more GLSL than the limit before parsing any of it, naming the definition', () => {
    const count = Math.floor(LIMITS.glslTotalLength / 1000) + 1;
    const r = compileGraph(scene(count, 1000, 100));
    expect(parses.count).toBe(0);
    expect(r.ok).toBe(false);
    expect(r.diagnostics.map((d) => [d.code, d.path, d.definition])).toEqual([
      ['too-large', `definitions[${count - 1}].glsl.code`, `g${100 + count - 1}`],
    ]);
  });
});
