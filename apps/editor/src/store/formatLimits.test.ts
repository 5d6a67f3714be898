import { describe, expect, it, vi } from 'vitest';
import { CATALOG } from '@sdfgraph/compiler';
import { createDocumentStore } from './documentStore';
import { createDrafts, DRAFTS_KEY } from './drafts';
import { emptyScene } from '../defaultScene';

// The editor takes its text limits from the format (packages/graph/src/limits.ts), never from its own
// copies: with the format's limits changed here (the empty scene's name 'Untitled' still fits), every
// place that cuts a name or label follows.
vi.mock('../../../../packages/graph/src/limits', async (importOriginal) => {
  const real = await importOriginal<typeof import('../../../../packages/graph/src/limits')>();
  return { ...real, LIMITS: { ...real.LIMITS, labelLength: 5, nameLength: 8 } };
});

describe('text limits come from the format', () => {
  it('cuts labels and scene names in the document store', () => {
    const s = createDocumentStore(emptyScene(), CATALOG);
    expect(s.getState().setLabel('output', 'abcdefghijkl')).toBeNull();
    expect(s.getState().setName('Stone arch')).toBeNull();
    expect(s.getState().doc.nodes[0].label).toBe('abcde');
    expect(s.getState().doc.name).toBe('Stone ar');
  });

  it('cuts the names of stored drafts', async () => {
    const stored = new Map<string, unknown>([
      [DRAFTS_KEY, [{ id: 'd1', name: 'Stone arch', text: '{}', savedAt: 1, reason: 'conflict' }]],
    ]);
    const drafts = createDrafts({ get: async (k) => stored.get(k), set: async (k, v) => void stored.set(k, v) });
    await drafts.load();
    expect(drafts.state.getState().drafts.map((d) => d.name)).toEqual(['Stone ar']);
  });
});
