import { describe, expect, it } from 'vitest';
import type { Diagnostic } from '@sdfgraph/graph';
import { diagnosticProblems, parsePath, runCase } from './oracle.js';

const diag = (path: string, message: string): Diagnostic => ({ severity: 'error', code: 'x', path, message });
const doc = { nodes: [{ id: 'a', params: { radius: 1 } }], render: { 'a b': 1 } };

describe('fuzz oracle', () => {
  it('parses the paths diagnostics use', () => {
    expect(parsePath('nodes[3].params.radius')).toEqual(['nodes', 3, 'params', 'radius']);
    expect(parsePath('render["a b"].x')).toEqual(['render', 'a b', 'x']);
    expect(parsePath('nodes[')).toBeNull();
  });

  it('accepts a readable diagnostic that points into the document, or at a missing field', () => {
    expect(
      diagnosticProblems(diag('nodes[0].params.radius', 'Node "a": radius must be a number.'), doc, 'object'),
    ).toEqual([]);
    expect(
      diagnosticProblems(diag('nodes[0].kind', 'nodes[0].kind is missing (expected a string).'), doc, 'text'),
    ).toEqual([]);
    expect(diagnosticProblems(diag('render["a b"]', 'Render option "a b" is unknown.'), doc, 'object')).toEqual([]);
    expect(diagnosticProblems(diag('(file)', 'The file is larger than 4 MB.'), undefined, 'bytes')).toEqual([]);
  });

  it('flags jargon, unfinished sentences, control characters, long messages and stray paths', () => {
    const problems = (path: string, message: string) =>
      diagnosticProblems(diag(path, message), doc, 'object').join('; ');
    expect(problems('nodes[0]', 'nodes[0] Invalid key in record.')).toMatch(/jargon/);
    expect(problems('nodes[0]', 'nodes[0] must be a object (found array).')).toMatch(/jargon/);
    expect(problems('nodes[0]', 'Node "a" is wrong')).toMatch(/full stop/);
    expect(problems('nodes[0]', 'Kind "\n" is unknown.')).toMatch(/control/);
    expect(problems('nodes[0]', `Kind "${'x'.repeat(500)}" is unknown.`)).toMatch(/characters/);
    expect(problems('nodes[5].id', 'Node "a" is wrong.')).toMatch(/does not point/);
    expect(problems('(file)', 'The file is wrong.')).toMatch(/no file/);
  });

  it('catches an exception and a failed expectation as problems of the case', () => {
    const hostile = {
      get format(): never {
        throw new Error('no');
      },
    };
    const r = runCase(
      { fault: 't', note: '', input: { type: 'text', text: '{}' }, expect: { ok: true } },
      { glslang: false, bake: false, limitMs: 2000 },
    );
    expect(r.problems.join()).toMatch(/expected acceptance/);
    expect(
      runCase(
        { fault: 't', note: '', input: { type: 'object', value: hostile } },
        { glslang: false, bake: false, limitMs: 2000 },
      ).problems.join(),
    ).toMatch(/unreadable" for plain data/);
  });
});
