import { describe, expect, it } from 'vitest';
import { LIMITS } from '../limits.js';
import { testCatalog } from '../testing.js';
import { validateGraph } from '../validate.js';
import { blobDefinition, blobScene } from './testing.js';
import type { Definition } from './types.js';

const glsl = (id: string, length: number): Definition => ({
  id,
  name: id,
  params: [],
  shapes: [],
  glsl: { code: 'x'.repeat(length) },
});
const messages = (defs: Definition[]): string[] => {
  const r = validateGraph(blobScene([blobDefinition(), ...defs]), testCatalog());
  return r.ok ? [] : r.errors.map((d) => `${d.path} [${d.definition}]: ${d.message}`);
};

describe('the document-wide limit on GLSL code', () => {
  it('accepts bodies adding up to the limit and names the first definition past it', () => {
    const full = LIMITS.glslParsedLength;
    expect(LIMITS.glslTotalLength).toBe(6000);
    expect(messages([glsl('a', full), glsl('b', full), glsl('c', full)])).toEqual([]);
    expect(messages([glsl('a', full), glsl('b', full), glsl('c', full), glsl('d', 1), glsl('e', 1)])).toEqual([
      'definitions[4].glsl.code [d]: Definition "d": the GLSL code of this document\'s definitions comes to more than ' +
        '6000 characters with this one; at most 6000 are allowed in one scene, since every body is checked when the file opens.',
    ]);
  });

  it('counts only bodies short enough to be parsed: longer ones are refused without parsing', () => {
    expect(messages([glsl('long', LIMITS.glslCodeLength), glsl('a', 2000), glsl('b', 2000), glsl('c', 2000)])).toEqual(
      [],
    );
  });

  it('bounds what a hostile file makes the page parse: 200 bodies of 2000 characters are refused', () => {
    const many = Array.from({ length: LIMITS.definitions - 1 }, (_, i) => glsl(`g${i}`, LIMITS.glslParsedLength));
    expect(messages(many)).toHaveLength(1);
  });
});
