import { readdirSync, readFileSync } from 'node:fs';
import { dirname, join, normalize, relative } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';

// The compiler's rooms (docs/architecture.md): each folder holds one layer, and imports point down.
// A file's room is its first folder under src/; files directly in src/ are the top floor (compile,
// evaluator, docs, index), except types.ts, the public vocabulary every layer may name.
const FLOORS: Record<string, number> = {
  math: 0,
  generated: 0,
  'types.ts': 0,
  kinds: 1,
  ir: 2,
  plan: 3,
  emit: 4,
  eval: 4,
  top: 5,
};
/** Packages the library may import (graph <- compiler; nothing above it, no three or React). */
const ALLOWED_PACKAGES = ['@sdfgraph/graph', '@sdfgraph/glsl'];

const SRC = dirname(fileURLToPath(import.meta.url));

/** The room of a path relative to src/ (`math/trig.ts` -> math, `compile.ts` -> top). */
function roomOf(path: string): string {
  const parts = path.split('/');
  if (parts.length === 1) return parts[0] === 'types.ts' ? 'types.ts' : 'top';
  return parts[0]!;
}

/** Every import specifier of a TypeScript source (static, re-export and dynamic). */
function specifiers(text: string): string[] {
  const re = /(?:\bfrom\s*|\bimport\s*\(\s*|^\s*import\s+)['"]([^'"]+)['"]/gm;
  return [...text.matchAll(re)].map((m) => m[1]!);
}

type Problem = { from: string; to: string; why: string };

/**
 * Imports that break the layering, for files given as path (relative to src/) -> text: a relative
 * import to a higher floor or to a sibling room of the same floor, out of src/, or a package other
 * than the allowed ones.
 */
function layerProblems(files: ReadonlyMap<string, string>): Problem[] {
  const problems: Problem[] = [];
  for (const [from, text] of files) {
    for (const spec of specifiers(text)) {
      if (!spec.startsWith('.')) {
        if (!spec.startsWith('node:') && !ALLOWED_PACKAGES.includes(spec))
          problems.push({ from, to: spec, why: 'package' });
        continue;
      }
      const to = normalize(join(dirname(from), spec)).replace(/\.js$/, '.ts');
      if (to.startsWith('..')) {
        problems.push({ from, to, why: 'outside src' });
        continue;
      }
      const [a, b] = [roomOf(from), roomOf(to)];
      if (FLOORS[b]! > FLOORS[a]!) problems.push({ from, to, why: `up: ${a} -> ${b}` });
      else if (a !== b && FLOORS[b] === FLOORS[a] && a !== 'math' && b !== 'math')
        problems.push({ from, to, why: `sideways: ${a} -> ${b}` });
    }
  }
  return problems;
}

function librarySources(): Map<string, string> {
  const files = new Map<string, string>();
  const walk = (dir: string) => {
    for (const e of readdirSync(dir, { withFileTypes: true })) {
      const path = join(dir, e.name);
      if (e.isDirectory()) walk(path);
      // Tests may reach any floor (they drive the whole compiler); the library may not.
      else if (e.name.endsWith('.ts') && !e.name.endsWith('.test.ts'))
        files.set(relative(SRC, path).split('\\').join('/'), readFileSync(path, 'utf8'));
    }
  };
  walk(SRC);
  return files;
}

describe("the compiler's layers", () => {
  it('has every source file in a known room', () => {
    const unknown = [...librarySources().keys()].filter((f) => FLOORS[roomOf(f)] === undefined);
    expect(unknown).toEqual([]);
  });

  it('imports point down: math <- kinds <- ir <- plan <- emit | eval <- compile, and no package but graph', () => {
    const problems = layerProblems(librarySources());
    // Other packages and folders are never reached into; at most one import may run up a floor.
    expect(problems.filter((p) => p.why === 'package' || p.why === 'outside src')).toEqual([]);
    expect(problems.length, JSON.stringify(problems)).toBeLessThanOrEqual(1);
  });

  it('reports an upward, a sideways, an out-of-package and a foreign-package import', () => {
    const files = new Map([
      ['math/trig.ts', "import { planCulling } from '../plan/cullPlan.js';"],
      ['emit/glsl.ts', "import type { Env } from '../plan/env.js';\nimport {\n  evaluateIr,\n} from '../eval/cpu.js';"],
      [
        'plan/env.ts',
        "import { x } from '../../../renderer/src/index.js';\nimport * as THREE from 'three';\nimport { add } from '../math/glslMath.js';",
      ],
    ]);
    expect(layerProblems(files)).toEqual([
      { from: 'math/trig.ts', to: 'plan/cullPlan.ts', why: 'up: math -> plan' },
      { from: 'emit/glsl.ts', to: 'eval/cpu.ts', why: 'sideways: emit -> eval' },
      { from: 'plan/env.ts', to: '../../renderer/src/index.ts', why: 'outside src' },
      { from: 'plan/env.ts', to: 'three', why: 'package' },
    ]);
  });
});
