import type { Migration } from '../migrate.js';

/** What version 2 adds to every Material node, at the values that leave a version 1 scene looking the same. */
export const MATERIAL_V2_DEFAULTS = { roughness: 0.5, metalness: 0, emission: [0, 0, 0], emissionStrength: 0 } as const;

/**
 * The v1 -> v2 step for materials and lighting: Material nodes get the new params at their defaults
 * (no emission), and the render block says `lighting: 'classic'`, the paper's Phong model that
 * version 1 drew, so that a v1 file renders pixel for pixel as before (new scenes use `pbr`).
 * Values a file already holds are kept.
 */
export const addLookDefaults: Migration = (doc) => {
  const nodes = Array.isArray(doc.nodes)
    ? doc.nodes.map((n: unknown) => {
        if (!isRecord(n) || n.kind !== 'mat.material') return n;
        const params = isRecord(n.params) ? n.params : {};
        return { ...n, params: { ...MATERIAL_V2_DEFAULTS, emission: [0, 0, 0], ...params } };
      })
    : doc.nodes;
  const render = isRecord(doc.render) ? doc.render : {};
  return { ...doc, nodes, render: { lighting: 'classic', ...render } };
};

function isRecord(v: unknown): v is Record<string, unknown> {
  return typeof v === 'object' && v !== null && !Array.isArray(v);
}
