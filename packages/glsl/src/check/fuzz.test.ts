import { execFileSync } from 'node:child_process';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { checkCustomFunction, compileCustomCpu, printCustomFunction } from '../index.js';
import { CORPUS, SIGNATURE } from '../testing/corpus.js';

const dir = mkdtempSync(join(tmpdir(), 'sdfgraph-custom-fuzz-'));
let files = 0;

/** Null when glslangValidator accepts the fragment shader, else its output. */
function glslang(code: string): string | null {
  const file = join(dir, `f${files++}.frag`);
  writeFileSync(file, code);
  try {
    execFileSync('glslangValidator', [file], { stdio: 'pipe' });
    return null;
  } catch (e) {
    return (e as { stdout?: Buffer }).stdout?.toString() ?? String(e);
  }
}

const SHAPES = 'float sg_s0(vec3 q) { return length(q) - 1.0; }\nfloat sg_s1(vec3 q) { return q.y; }\n';
const CALL = 'float d = sg_c(vec3(0.1, 0.2, 0.3), 0.5, vec3(1.0));';

// Pieces that hostile or half-typed code is made of: the checker must refuse or accept each mix cleanly.
const TOKENS = [
  ';',
  '{',
  '}',
  '(',
  ')',
  'p',
  'q',
  '1',
  '1.0',
  '-',
  '*',
  '=',
  '.xyz',
  '[0]',
  '[3]',
  ',',
  'for',
  'while',
  'if',
  '#define X',
  'sg_x',
  'uniform',
  'gl_FragCoord',
  '1u',
  'return',
  'int i = 0;',
  'i++',
  'texture',
  'a(p)',
  'break;',
  '\n',
  '/*',
  '*/',
];

// Edits a body may survive, so that the accepted branch is exercised too.
const HARMLESS = [' ', '\n', '// note\n', '/* c */', '0.5', '2.0 * ', ' + 0.0', '-'];

const mutation = fc.record({
  body: fc.constantFrom(...Object.keys(CORPUS)),
  edits: fc.array(
    fc.oneof(
      fc.tuple(fc.nat(), fc.nat({ max: 6 }), fc.constantFrom(...TOKENS)),
      fc.tuple(fc.nat(), fc.constant(0), fc.constantFrom(...HARMLESS)),
    ),
    { minLength: 1, maxLength: 3 },
  ),
});

describe('checkCustomFunction on mutated bodies', () => {
  it('never throws, and what it accepts prints to GLSL that glslangValidator accepts (ES 1.00 and 3.00) and runs on the CPU', () => {
    let accepted = 0;
    fc.assert(
      fc.property(mutation, ({ body, edits }) => {
        let code = CORPUS[body]!;
        for (const [at, cut, token] of edits) {
          const i = at % (code.length + 1);
          code = code.slice(0, i) + token + code.slice(i + cut);
        }
        const r = checkCustomFunction(code, SIGNATURE);
        if (!r.ok) {
          expect(r.errors.length).toBeGreaterThan(0);
          for (const e of r.errors) expect(e.line).toBeGreaterThanOrEqual(1);
          return;
        }
        accepted++;
        const text = printCustomFunction(r.fn, { name: 'sg_c', shapeNames: ['sg_s0', 'sg_s1'] });
        expect(
          glslang(
            `#version 100\nprecision highp float;\n${SHAPES}${text}\nvoid main() { ${CALL} gl_FragColor = vec4(d); }\n`,
          ),
          code,
        ).toBeNull();
        expect(
          glslang(
            `#version 300 es\nprecision highp float;\nout vec4 o;\n${SHAPES}${text}\nvoid main() { ${CALL} o = vec4(d); }\n`,
          ),
          code,
        ).toBeNull();
        expect(
          typeof compileCustomCpu(r.fn)([0.1, 0.2, 0.3], { radius: 0.5, tint: [1, 1, 1] }, [() => 1, () => 2]),
        ).toBe('number');
      }),
      { numRuns: 160, seed: 1616 },
    );
    // Some mutations survive (an inserted newline or comment, a changed constant): the accepted branch ran.
    expect(accepted).toBeGreaterThan(3);
  });
});
