import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { PRESETS } from './index.js';
import { outputHashes, presetOutputs } from './outputs.js';

// The same GLSL for the same graph (issue 15): a refactor of the compiler must leave every output of
// every preset byte-identical. When a change is meant to alter outputs, regenerate the list with
// `node scripts/dumpOutputs.mjs /tmp/after --hashes packages/presets/golden/outputs.sha256` and say why
// in the commit (dump the old tree too and diff the two folders to read the change).
const HASH_FILE = new URL('../golden/outputs.sha256', import.meta.url);

/** name -> hash from `sha256  name` lines. */
function parseHashes(text: string): Map<string, string> {
  return new Map(
    text
      .split('\n')
      .filter((l) => l.trim() !== '')
      .map((l) => {
        const [hash, name] = l.split(/\s+/);
        return [name!, hash!];
      }),
  );
}

/** The outputs that differ, appeared or went, by `preset.target` name. */
function compareHashes(expectedText: string, actualText: string) {
  const expected = parseHashes(expectedText);
  const actual = parseHashes(actualText);
  return {
    changed: [...actual]
      .filter(([name, hash]) => expected.has(name) && expected.get(name) !== hash)
      .map(([name]) => name),
    added: [...actual.keys()].filter((name) => !expected.has(name)),
    missing: [...expected.keys()].filter((name) => !actual.has(name)),
  };
}

describe('compiler outputs of every preset', () => {
  it('are byte-identical to the committed hashes (golden/outputs.sha256)', () => {
    const actual = outputHashes(presetOutputs());
    // One readable list naming each preset.target that differs, rather than hundreds of hash pairs.
    expect(compareHashes(readFileSync(HASH_FILE, 'utf8'), actual)).toEqual({ changed: [], added: [], missing: [] });
    // 44 outputs a preset (targets x feature variants x modes), so a preset left out of the list fails too.
    expect(actual.split('\n').filter(Boolean)).toHaveLength(44 * PRESETS.length);
  });

  it('name a changed, an added and a missing output', () => {
    const before = outputHashes([
      { name: 'a.snippet', text: 'x' },
      { name: 'a.webgl2', text: 'y' },
      { name: 'b.webgl1', text: 'z' },
    ]);
    const after = outputHashes([
      { name: 'a.snippet', text: 'x' },
      { name: 'a.webgl2', text: 'y ' },
      { name: 'c.webgl1', text: 'z' },
    ]);
    expect(compareHashes(before, after)).toEqual({ changed: ['a.webgl2'], added: ['c.webgl1'], missing: ['b.webgl1'] });
  });
});
