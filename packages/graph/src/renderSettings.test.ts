import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { parseDocument } from './format.js';
import { RENDER_SETTINGS } from './renderSettings.js';
import { testCatalog } from './testing.js';
import type { SceneDocument } from './types.js';
import { validateGraph } from './validate.js';

const catalog = testCatalog();
const withRender = (render: unknown): SceneDocument =>
  ({
    format: 'sdfgraph',
    version: 1,
    nodes: [
      { id: 's', kind: 'sdf.sphere', params: { radius: 1 }, position: { x: 0, y: 0 } },
      { id: 'out', kind: 'scene.output', params: {}, position: { x: 200, y: 0 } },
    ],
    edges: [{ from: { node: 's', port: 'out' }, to: { node: 'out', port: 'shape' } }],
    output: 'out',
    render,
  }) as SceneDocument;
const problems = (render: unknown) => {
  const r = validateGraph(withRender(render), catalog);
  return r.ok ? [] : r.errors.map((e) => ({ path: e.path, message: e.message }));
};

describe('the render block', () => {
  it('accepts every kind of option at the ends of its range', () => {
    const render = {
      mode: 'quality',
      maxSteps: 4096,
      epsilon: 1e-6,
      shadows: false,
      lightDirection: [0, -1, 0],
      background: [0, 1, 0.5],
      aaSamples: 9,
      controls: 'none',
    };
    const r = validateGraph(withRender(render), catalog);
    expect(r.ok && r.value.render).toEqual(render);
  });

  it('refuses a misspelt option, naming it and the nearest option', () => {
    expect(problems({ maxStep: 64 })).toEqual([
      { path: 'render.maxStep', message: 'Render option "maxStep" is unknown; the nearest option is "maxSteps".' },
    ]);
    expect(problems({ lightDir: [1, 1, 1] })).toEqual([
      {
        path: 'render.lightDir',
        message: 'Render option "lightDir" is unknown; the nearest option is "lightDirection".',
      },
    ]);
    expect(problems({ 'a b': 1 })).toEqual([
      { path: 'render["a b"]', message: 'Render option "a b" is unknown; docs/format.md lists the render options.' },
    ]);
  });

  it('refuses keys that only exist on every object (toString, constructor)', () => {
    expect(problems({ toString: 1, hasOwnProperty: true })).toEqual([
      {
        path: 'render.toString',
        message: 'Render option "toString" is unknown; docs/format.md lists the render options.',
      },
      {
        path: 'render.hasOwnProperty',
        message: 'Render option "hasOwnProperty" is unknown; docs/format.md lists the render options.',
      },
    ]);
    const r = parseDocument(JSON.stringify(withRender({ toString: 1 })), catalog);
    expect(r.ok ? [] : r.errors.map((e) => e.path)).toEqual(['render.toString']);
  });

  it('refuses a value of the wrong type, saying what is allowed and what was found', () => {
    // In the table's order.
    expect(problems({ shadows: 'yes', maxSteps: '64', background: 'red', lightDirection: { x: 1 } })).toEqual([
      { path: 'render.maxSteps', message: 'render.maxSteps must be a whole number from 1 to 4096 (got "64").' },
      {
        path: 'render.lightDirection',
        message: 'render.lightDirection must be a direction [x, y, z] (found an object).',
      },
      {
        path: 'render.background',
        message: 'render.background must be a colour [r, g, b] with each component from 0 to 1 (got "red").',
      },
      { path: 'render.shadows', message: 'render.shadows must be true or false (got "yes").' },
    ]);
  });

  it('refuses an enum value outside its options, listing them', () => {
    expect(problems({ mode: 'colour', bounds: 2 })).toEqual([
      {
        path: 'render.mode',
        message: 'render.mode must be one of "color", "depth", "steps", "normals", "quality" (got "colour").',
      },
      { path: 'render.bounds', message: 'render.bounds must be one of "auto", "on", "off" (got 2).' },
    ]);
  });

  it('refuses numbers out of range, fractional counts and values off the choices, instead of clamping them', () => {
    expect(
      problems({
        maxSteps: -5,
        epsilon: 0.5,
        reflectionBounces: 1.5,
        aaSamples: 2,
        background: [0, 1.5, 0],
        lightDirection: [0, 0, 0],
      }),
    ).toEqual([
      { path: 'render.maxSteps', message: 'render.maxSteps must be a whole number from 1 to 4096 (got -5).' },
      { path: 'render.epsilon', message: 'render.epsilon must be a number from 0.000001 to 0.1 (got 0.5).' },
      {
        path: 'render.lightDirection',
        message: 'render.lightDirection must not be [0, 0, 0]: a direction needs a length.',
      },
      { path: 'render.background[1]', message: 'render.background[1] must be a number from 0 to 1 (got 1.5).' },
      {
        path: 'render.reflectionBounces',
        message: 'render.reflectionBounces must be a whole number from 0 to 3 (got 1.5).',
      },
      { path: 'render.aaSamples', message: 'render.aaSamples must be 1, 4 or 9 (got 2).' },
    ]);
  });

  it('refuses a render block that is not an object', () => {
    expect(problems([1, 2])).toEqual([{ path: 'render', message: 'render must be an object (found array).' }]);
  });

  it('is listed in docs/format.md with every range and choice', () => {
    const doc = readFileSync(new URL('../../../docs/format.md', import.meta.url), 'utf8');
    for (const [key, spec] of Object.entries(RENDER_SETTINGS)) {
      const written =
        'choices' in spec
          ? `\`${key}\` ${spec.choices.slice(0, -1).join(', ')} or ${spec.choices.at(-1)}`
          : 'min' in spec
            ? `\`${key}\` ${spec.min}-${spec.max}`
            : 'options' in spec
              ? `\`${key}\` (${spec.options.map((o) => `\`${o}\``).join(', ')})`
              : `\`${key}\``;
      expect(doc, key).toContain(written);
    }
  });
});
