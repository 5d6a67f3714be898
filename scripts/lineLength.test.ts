import { execFileSync } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');

/** Prettier wraps code at 120 columns but cannot break strings, templates or comments; past this, a person must. */
const MAX_LINE = 160;

/**
 * Lines allowed past MAX_LINE, as `path: line text` (the text, not the number, so an edit above does not
 * move them). Empty: every long line could be broken. An entry needs a reason in a comment beside it.
 */
const ALLOWED = new Set<string>([]);

/** Where checked: source files, never build output, installed packages or generated code. */
const SOURCE = /\.(ts|tsx|mjs|js)$/;
const SKIPPED = /(^|\/)(dist|node_modules|generated)\//;

/** `path:line: length` for each line of `text` longer than MAX_LINE that ALLOWED does not hold. */
function longLines(path: string, text: string): string[] {
  return text
    .split('\n')
    .map((line, i) => ({ line, at: `${path}:${i + 1}: ${line.length}` }))
    .filter(({ line }) => line.length > MAX_LINE && !ALLOWED.has(`${path}: ${line}`))
    .map(({ at }) => at);
}

describe('source line length', () => {
  it('names each line over the limit by file and line number', () => {
    const text = ['short', 'x'.repeat(MAX_LINE), 'y'.repeat(MAX_LINE + 1), '', `'${'z'.repeat(200)}'`].join('\n');
    expect(longLines('a/b.ts', text)).toEqual(['a/b.ts:3: 161', 'a/b.ts:5: 202']);
  });

  it(`keeps every tracked source file within ${MAX_LINE} characters a line`, () => {
    const files = execFileSync('git', ['ls-files', '-z'], { cwd: root, encoding: 'utf8' })
      .split('\0')
      .filter((f) => SOURCE.test(f) && !SKIPPED.test(f) && existsSync(join(root, f)));
    // A run outside a git checkout would pass by checking nothing; this makes that a failure.
    expect(files.length).toBeGreaterThan(100);
    const long = files.flatMap((f) => longLines(f, readFileSync(join(root, f), 'utf8')));
    expect(long, 'break these lines (string + string, or a comment over several lines)').toEqual([]);
  });
});
