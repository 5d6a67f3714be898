import { describe, expect, it } from 'vitest';
import { RENDER_SETTINGS, type RenderSettingSpec } from '@sdfgraph/graph';
import { optionsFromSettings, RENDER_OPTION_TABLE, type OptionDescription } from './options.js';

/** The part of a renderer option that the scene format checks, in the graph table's shape. */
function formatPart(d: OptionDescription): RenderSettingSpec {
  switch (d.type) {
    case 'float':
    case 'int':
      return d.choices
        ? { type: d.type, min: d.min, max: d.max, choices: d.choices }
        : { type: d.type, min: d.min, max: d.max };
    case 'enum':
      return { type: 'enum', options: d.options };
    default:
      return { type: d.type };
  }
}

describe("the scene format's render options (packages/graph RENDER_SETTINGS)", () => {
  it('name the same options, in the same order, with the same types, ranges and choices as the renderer table', () => {
    expect(Object.keys(RENDER_SETTINGS)).toEqual(RENDER_OPTION_TABLE.map((d) => d.key));
    for (const d of RENDER_OPTION_TABLE)
      expect(RENDER_SETTINGS[d.key as keyof typeof RENDER_SETTINGS], d.key).toEqual(formatPart(d));
  });

  it('are read from a render block by own keys only (toString is no option)', () => {
    expect(optionsFromSettings({ toString: 1, maxSteps: 64 } as never)).toEqual({
      options: { maxSteps: 64 },
      unknownKeys: ['toString'],
    });
  });
});
