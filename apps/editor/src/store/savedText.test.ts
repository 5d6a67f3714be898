import { describe, expect, it } from 'vitest';
import { CATALOG } from '@sdfgraph/compiler';
import { LIMITS, parseDocument, serializeDocument } from '@sdfgraph/graph';
import { parseSaved, serializeForSave, sizeProblem, textBytes } from './savedText';
import { largeScene } from './testScenes';
import { emptyScene } from '../defaultScene';

const MB = 1024 * 1024;

describe('the text the editor saves', () => {
  it('opens again at any size the editor accepts (a 3.9 MB scene, over 4 MB pretty)', () => {
    const doc = largeScene();
    const compact = textBytes(JSON.stringify(doc));
    expect(compact / MB).toBeGreaterThan(3.85);
    expect(compact).toBeLessThan(LIMITS.fileBytes);
    // The old writer: pretty over the limit, so its own save did not open.
    const pretty = serializeDocument(doc);
    expect(textBytes(pretty)).toBeGreaterThan(LIMITS.fileBytes);
    expect(parseDocument(pretty, CATALOG)).toMatchObject({ ok: false, errors: [{ code: 'too-large' }] });

    const text = serializeForSave(doc);
    expect(textBytes(text)).toBe(compact + textBytes('\n'));
    const r = parseDocument(text, CATALOG);
    expect(r.ok && r.value).toEqual(doc);
    expect(sizeProblem(doc)).toBeNull();
  });

  it('stays pretty when that fits', () => {
    const doc = emptyScene();
    expect(serializeForSave(doc)).toBe(serializeDocument(doc));
  });

  it('reads an earlier pretty save over the limit by its compact size', () => {
    const r = parseSaved(serializeDocument(largeScene()), CATALOG);
    expect(r.ok && r.value.nodes).toHaveLength(4992);
  });

  it('names the size of a scene too large to save', () => {
    const doc = largeScene();
    // Three-byte characters: 600 bytes a label.
    const big = {
      ...doc,
      nodes: doc.nodes.map((n) => (n.kind === 'sdf.sphere' ? { ...n, label: '€'.repeat(200) } : n)),
    };
    expect(sizeProblem(big)).toMatch(/^The scene would be 4\.\d MB, and a scene file holds at most 4\.0 MB\.$/);
    expect(parseSaved(serializeForSave(big), CATALOG)).toMatchObject({ ok: false, errors: [{ code: 'too-large' }] });
  });

  it('counts UTF-8 bytes as TextEncoder does', () => {
    for (const s of ['abc', 'é', '€', '😀', 'a😀é€']) expect(textBytes(s)).toBe(new TextEncoder().encode(s).length);
  });
});
