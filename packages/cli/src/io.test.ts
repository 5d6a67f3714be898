import { spawnSync } from 'node:child_process';
import { closeSync, ftruncateSync, mkdtempSync, openSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { sampleDocument } from '@sdfgraph/compiler';
import { LIMITS, serializeDocument } from '@sdfgraph/graph';

// The built CLI, run as a user runs it. Old code read a whole file before checking its size (a
// 1.9 GB file: 12 s and 2 GB of memory) and `validate /dev/zero` grew without end.
const BIN = join(__dirname, '../bin/sdfgraph.js');
const dir = mkdtempSync(join(tmpdir(), 'sdfgraph-io-'));
const run = (...args: string[]) => spawnSync(process.execPath, [BIN, ...args], { encoding: 'utf8', timeout: 20000 });
const LIMIT_TEXT = `4 MB (${LIMITS.fileBytes} bytes), the limit for a scene file`;

/** A sparse file of `bytes` bytes (no disk blocks written). */
function sparse(name: string, bytes: number): string {
  const path = join(dir, name);
  const fd = openSync(path, 'w');
  ftruncateSync(fd, bytes);
  closeSync(fd);
  return path;
}

describe('reading scene files', () => {
  afterAll(() => rmSync(dir, { recursive: true, force: true }));

  it('refuses a 1.9 GB file from its size, before reading it', () => {
    const big = sparse('big.sdfgraph.json', 1900 * 1024 * 1024);
    const t0 = performance.now();
    const r = run('validate', big);
    const ms = performance.now() - t0;
    expect(r.status).toBe(1);
    expect(r.stderr).toBe(
      `sdfgraph: cannot read ${big}: it has ${1900 * 1024 * 1024} bytes, more than ${LIMIT_TEXT}\n`,
    );
    // Reading 1.9 GB takes seconds; a stat takes nothing (generous for 2 loaded cores).
    expect(ms).toBeLessThan(5000);
  });

  it('refuses /dev/zero, whose size reads as 0, after at most the limit plus one byte', () => {
    // Under a 2 GB address-space limit, so that code which reads without end fails fast instead of
    // filling the machine's memory.
    const r = spawnSync('bash', ['-c', `ulimit -v 2000000; exec "${process.execPath}" "${BIN}" validate /dev/zero`], {
      encoding: 'utf8',
      timeout: 20000,
    });
    expect(r.error).toBeUndefined(); // not killed by the 20 s timeout
    expect(r.status).toBe(1);
    expect(r.stderr).toBe(`sdfgraph: cannot read /dev/zero: it has more than ${LIMIT_TEXT}\n`);
  });

  it('accepts a file of exactly the limit and refuses one byte more; every command reads the same way', () => {
    const text = serializeDocument(sampleDocument('sdf.sphere'));
    const atLimit = join(dir, 'at-limit.sdfgraph.json');
    writeFileSync(atLimit, text + ' '.repeat(LIMITS.fileBytes - Buffer.byteLength(text)));
    expect(run('validate', atLimit).stdout).toMatch(/: valid \(/);
    const over = join(dir, 'over.sdfgraph.json');
    writeFileSync(over, text + ' '.repeat(LIMITS.fileBytes - Buffer.byteLength(text) + 1));
    for (const args of [
      ['validate', over],
      ['compile', over],
      ['eval', over, '0,0,0'],
      ['render', over, '-o', join(dir, 'x.png')],
    ]) {
      const r = run(...args);
      expect(r.status).toBe(1);
      expect(r.stderr).toBe(
        `sdfgraph: cannot read ${over}: it has ${LIMITS.fileBytes + 1} bytes, more than ${LIMIT_TEXT}\n`,
      );
    }
  });

  it('names a directory as such', () => {
    const r = run('validate', dir);
    expect(r.status).toBe(1);
    expect(r.stderr).toBe(`sdfgraph: cannot read ${dir}: it is a directory\n`);
  });
});
