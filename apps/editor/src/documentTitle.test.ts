import { describe, expect, it } from 'vitest';
import { documentTitle } from './documentTitle';

describe('tab title', () => {
  it('names the scene and marks edits that are not saved yet', () => {
    expect(documentTitle('Stone arch', 'saved')).toBe('Stone arch — sdfgraph');
    expect(documentTitle('Stone arch', 'conflict')).toBe('Stone arch — sdfgraph');
    expect(documentTitle('Stone arch', 'unsaved')).toBe('• Stone arch — sdfgraph');
    expect(documentTitle('Stone arch', 'saving')).toBe('• Stone arch — sdfgraph');
    expect(documentTitle('Stone arch', 'error')).toBe('• Stone arch — sdfgraph');
    expect(documentTitle(undefined, 'saved')).toBe('Untitled — sdfgraph');
    expect(documentTitle('   ', 'saved')).toBe('Untitled — sdfgraph');
  });
});
