import { describe, expect, it } from 'vitest';
import type { BackendProgram, CompileOutcome } from './backend/types.js';
import { ProgramCache } from './programCache.js';

const ok = (id: number): CompileOutcome => ({ ok: true, program: { id } });
const id = (o: CompileOutcome | undefined) => (o?.ok ? o.program.id : null);

describe('ProgramCache', () => {
  it('answers the exact source it was given, and nothing else', () => {
    const cache = new ProgramCache(() => {});
    cache.put('void main(){}', ok(1), null);
    expect(id(cache.get('void main(){}'))).toBe(1);
    expect(cache.get('void main(){} ')).toBeUndefined();
  });
  it('evicts the least recently used entry and releases its program', () => {
    const released: number[] = [];
    const cache = new ProgramCache((p: BackendProgram) => released.push(p.id), 2);
    cache.put('a', ok(1), null);
    cache.put('b', ok(2), null);
    cache.get('a');
    cache.put('c', ok(3), null);
    expect(released).toEqual([2]);
    expect(id(cache.get('a'))).toBe(1);
    expect(cache.get('b')).toBeUndefined();
  });
  it('never evicts the program in use', () => {
    const released: number[] = [];
    const cache = new ProgramCache((p: BackendProgram) => released.push(p.id), 1);
    const inUse = ok(1);
    cache.put('a', inUse, null);
    cache.put('b', ok(2), inUse.ok ? inUse.program : null);
    expect(released).toEqual([]);
    expect(cache.size).toBe(2);
  });
  it('keeps failures, so a rejected source is not compiled again', () => {
    const cache = new ProgramCache(() => {});
    cache.put('bad', { ok: false, log: 'ERROR: 0:3', lineShift: 0 }, null);
    expect(cache.get('bad')).toEqual({ ok: false, log: 'ERROR: 0:3', lineShift: 0 });
  });
  it('forgets without releasing after a context loss, and releases everything on dispose', () => {
    const released: number[] = [];
    const cache = new ProgramCache((p: BackendProgram) => released.push(p.id));
    cache.put('a', ok(1), null);
    cache.forget();
    expect(released).toEqual([]);
    cache.put('b', ok(2), null);
    cache.dispose();
    expect(released).toEqual([2]);
  });
});
