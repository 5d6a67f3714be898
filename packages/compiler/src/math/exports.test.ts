import { readdirSync, readFileSync } from 'node:fs';
import { dirname, join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';

// The ground floor holds only maths the compiler uses: an export that nothing imports is dead code
// (issue 15 removed smoothstep, fract, v3, vmin, vmod and aroundOrigin, which nothing called).
const MATH = dirname(fileURLToPath(import.meta.url));
const SRC = join(MATH, '..');

function sources(dir: string, out = new Map<string, string>()): Map<string, string> {
  for (const e of readdirSync(dir, { withFileTypes: true })) {
    const path = join(dir, e.name);
    if (e.isDirectory()) sources(path, out);
    else if (e.name.endsWith('.ts') && !e.name.endsWith('.test.ts'))
      out.set(relative(SRC, path).split('\\').join('/'), readFileSync(path, 'utf8'));
  }
  return out;
}

/** Names each module (by file name without extension) is imported under, across `files`. */
function importedNames(files: ReadonlyMap<string, string>): Map<string, Set<string>> {
  const byModule = new Map<string, Set<string>>();
  for (const text of files.values()) {
    for (const m of text.matchAll(
      /import\s+(?:type\s+)?\{([^}]*)\}\s*from\s*'([^']+)'|export\s+(?:type\s+)?\{([^}]*)\}\s*from\s*'([^']+)'/g,
    )) {
      const names = m[1] ?? m[3]!;
      const module = (m[2] ?? m[4]!).split('/').pop()!.replace(/\.js$/, '');
      const set = byModule.get(module) ?? new Set<string>();
      for (const n of names.split(','))
        set.add(
          n
            .trim()
            .replace(/^type\s+/, '')
            .split(/\s+as\s+/)[0]!,
        );
      byModule.set(module, set);
    }
  }
  return byModule;
}

/** Exports of `text` that are neither imported elsewhere nor used by the module itself. */
function unusedExports(module: string, text: string, imported: Map<string, Set<string>>): string[] {
  const names = [...text.matchAll(/^export (?:const|function|interface|type) (\w+)/gm)].map((m) => m[1]!);
  const ownUses = (n: string) => text.match(new RegExp(`\\b${n}\\b`, 'g'))!.length > 1;
  return names.filter((n) => !imported.get(module)?.has(n) && !ownUses(n));
}

describe('the math room', () => {
  it('exports only what the library uses', () => {
    const files = sources(SRC);
    const imported = importedNames(files);
    const unused = [...files]
      .filter(([p]) => p.startsWith('math/'))
      .flatMap(([p, text]) => unusedExports(p.slice(5, -3), text, imported).map((n) => `${p}: ${n}`));
    expect(unused).toEqual([]);
  });

  it('finds an export nobody imports', () => {
    const text = 'export const mix = (a: number) => a;\nexport const fract = (x: number) => x - Math.floor(x);\n';
    const imported = importedNames(
      new Map([['kinds/a.ts', "import { mix } from '../math/glslMath.js';\nconst s = 'fract(p)';"]]),
    );
    expect(unusedExports('glslMath', text, imported)).toEqual(['fract']);
  });
});
