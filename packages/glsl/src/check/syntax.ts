import type { CustomError } from '../types.js';

/**
 * The most characters a body may have. The format allows 20000, but the parser is slow: about 40-90 µs of CPU
 * per character, linear (a 2000-character body 80-190 ms of CPU on the 2 loaded dev cores; earlier wall-clock
 * figures of 1.7 s were the load), so a body is held to 2000. Must equal LIMITS.glslParsedLength of
 * @sdfgraph/graph, whose LIMITS.glslTotalLength bounds the parsed code of a whole document.
 */
export const MAX_CODE_LENGTH = 2000;

/**
 * Problems found before parsing, in the characters themselves: preprocessor lines (GLSL ES 3.00 §3.4; the
 * parser would keep them as opaque text), line continuations, and characters outside the GLSL character set
 * (§3.1) in code, where a driver may reject them. Comments may hold anything: the printer drops them.
 */
export function syntaxErrors(code: string): CustomError[] {
  if (code.length > MAX_CODE_LENGTH)
    return [
      {
        line: 1,
        column: 1,
        message: `The code has ${code.length} characters; a node body may have at most ${MAX_CODE_LENGTH}`,
      },
    ];
  const errors: CustomError[] = [];
  const lines = withoutComments(code).split('\n');
  lines.forEach((text, i) => {
    const hash = /^\s*#/.exec(text);
    if (hash)
      errors.push({
        line: i + 1,
        column: hash[0].length,
        message: 'Preprocessor directives (#define, #if, ...) are not allowed in a node body',
      });
    const bad = /[^\x20-\x7e\t\r]/.exec(text) ?? /\\/.exec(text);
    if (bad) {
      const c = bad[0];
      const shown =
        c === '\\'
          ? 'a backslash'
          : `the character ${JSON.stringify(c)} (U+${c.codePointAt(0)!.toString(16).toUpperCase().padStart(4, '0')})`;
      errors.push({
        line: i + 1,
        column: bad.index + 1,
        message: `GLSL code cannot contain ${shown} outside comments`,
      });
    }
  });
  return errors;
}

/** The code with every comment replaced by spaces (newlines kept), so positions stay where they were. */
export function withoutComments(code: string): string {
  return code.replace(/\/\*[\s\S]*?(\*\/|$)|\/\/[^\n]*/g, (c) => c.replace(/[^\n]/g, ' '));
}
