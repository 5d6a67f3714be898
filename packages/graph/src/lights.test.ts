import { describe, expect, it } from 'vitest';
import { migrateDocument } from './migrate.js';
import { lightsSchema, newLight, type Light } from './lights.js';
import { addLookDefaults } from './migrations/v1Look.js';

const sun: Light = {
  type: 'directional',
  direction: [-0.5, 0.8, 0.3],
  color: [1, 0.95, 0.9],
  intensity: 1,
  shadows: true,
  softness: 16,
};
const lamp: Light = {
  type: 'point',
  position: [2, 3, 1],
  color: [1, 0.6, 0.3],
  intensity: 4,
  shadows: false,
  softness: 16,
};
const messages = (v: unknown) => {
  const r = lightsSchema.safeParse(v);
  return r.success ? [] : r.error.issues.map((i) => `${i.path.join('.')}: ${i.message}`);
};

describe('lights', () => {
  it('accept up to four directional and point lights, as FORMAT-V2 shows them', () => {
    expect(messages([sun, lamp])).toEqual([]);
    expect(messages([sun, lamp, newLight('point', 2), newLight('directional', 3)])).toEqual([]);
  });

  it('refuse a fifth light, a light without its place, a zero direction and values out of range, saying where', () => {
    expect(messages([sun, sun, sun, sun, sun])).toEqual([': may hold at most 4 lights']);
    expect(messages([{ ...lamp, position: undefined }])).toEqual([
      '0.position: must be a list of three numbers [x, y, z]',
    ]);
    expect(messages([{ ...sun, direction: [0, 0, 0] }])).toEqual([
      '0.direction: must not be [0, 0, 0]: a direction needs a length',
    ]);
    expect(messages([{ ...sun, intensity: -1 }])).toEqual(['0.intensity: must be from 0 to 100']);
    expect(messages([{ ...sun, color: [2, 0, 0] }])).toEqual(['0.color.0: must be a number from 0 to 1']);
    expect(messages([{ ...sun, type: 'spot' }])).toEqual(['0.type: must have a "type" of "directional" or "point"']);
    expect(messages([{ ...lamp, extra: 1 }]).length).toBe(1);
  });
});

describe('the v1 -> v2 step for materials and lighting', () => {
  const v1 = {
    format: 'sdfgraph',
    version: 1,
    nodes: [
      { id: 'm', kind: 'mat.material', params: { color: [1, 0, 0], reflectivity: 0.2 }, position: { x: 0, y: 0 } },
      { id: 's', kind: 'sdf.sphere', params: { radius: 1 }, position: { x: 0, y: 0 } },
    ],
    edges: [],
    output: 's',
    render: { fogDensity: 0.1 },
  };

  it('gives Material nodes the new params at their no-change values and keeps the classic lighting', () => {
    const r = migrateDocument(v1);
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    const nodes = r.doc.nodes as { params: Record<string, unknown> }[];
    expect(nodes[0].params).toEqual({
      color: [1, 0, 0],
      reflectivity: 0.2,
      roughness: 0.5,
      metalness: 0,
      emission: [0, 0, 0],
      emissionStrength: 0,
    });
    expect(nodes[1].params).toEqual({ radius: 1 });
    expect(r.doc.render).toEqual({ lighting: 'classic', fogDensity: 0.1 });
    expect(r.doc.version).toBe(2);
  });

  it('adds a render block where there was none, and keeps what a file already says', () => {
    const { render: _r, ...bare } = v1;
    expect(addLookDefaults(bare).render).toEqual({ lighting: 'classic' });
    const set = { ...v1, render: { lighting: 'pbr' } };
    expect(addLookDefaults(set).render).toEqual({ lighting: 'pbr' });
  });
});
