import { describe, expect, it } from 'vitest';
import { emptySceneHint } from './emptyScene';

const output = { id: 'output', kind: 'scene.output', params: {}, position: { x: 0, y: 0 } };
const sphere = { id: 'sphere1', kind: 'sdf.sphere', params: {}, position: { x: 0, y: 0 } };

describe('empty scene hint', () => {
  it('after New: add a shape from the palette, then connect it to Scene Output', () => {
    const hint = emptySceneHint({ nodes: [output], edges: [], output: 'output' });
    expect(hint?.title).toBe('Empty scene');
    expect(hint?.text).toBe(
      'Add a shape from the palette on the left (Sphere or Box, under Primitives), then connect it to Scene Output.',
    );
  });
  it('with shapes but no wire to the output: connect one', () => {
    const wired = { from: { node: 'sphere1', port: 'out' }, to: { node: 'other', port: 'a' } };
    const hint = emptySceneHint({ nodes: [output, sphere], edges: [wired], output: 'output' });
    expect(hint?.title).toBe('Nothing connected to Scene Output');
    expect(hint?.how).toMatch(/^Drag from the shape’s output dot/);
  });
  it('goes once a shape reaches the output', () => {
    const edge = { from: { node: 'sphere1', port: 'out' }, to: { node: 'output', port: 'shape' } };
    expect(emptySceneHint({ nodes: [output, sphere], edges: [edge], output: 'output' })).toBeNull();
  });
});
