import { readdirSync, readFileSync } from 'node:fs';
import { dirname, join, relative, resolve, sep } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';

// Issue 15, item 7: the editor's folders import downwards only. A helper two rooms need lives in
// shared/ (or store/), never in one of the rooms, so no room reaches sideways into another.
// panels/ is the shell that hosts the rooms (the right-hand tabs, the dialogs) and may import them.
const src = dirname(fileURLToPath(import.meta.url));

/** Which other folders each folder may import from; a folder may always import itself and src/ root files. */
const MAY_IMPORT: Record<string, readonly string[]> = {
  store: [],
  debug: [],
  shared: ['store'],
  canvas: ['shared', 'store'],
  inspector: ['shared', 'store'],
  viewport: ['shared', 'store'],
  timeline: ['shared', 'store'],
  panels: ['canvas', 'inspector', 'viewport', 'mesh', 'timeline', 'shared', 'store'],
};

function sources(dir: string): string[] {
  return readdirSync(dir, { withFileTypes: true }).flatMap((e) =>
    e.isDirectory() ? sources(join(dir, e.name)) : /\.tsx?$/.test(e.name) ? [join(dir, e.name)] : [],
  );
}

/** The top folder under src/ that `file` sits in ('' for src/ itself). */
const roomOf = (file: string) => {
  const parts = relative(src, file).split(sep);
  return parts.length > 1 ? parts[0] : '';
};

describe('editor folders', () => {
  it('import only the folders below them', () => {
    const sideways: string[] = [];
    for (const [room, allowed] of Object.entries(MAY_IMPORT)) {
      for (const file of sources(join(src, room))) {
        for (const m of readFileSync(file, 'utf8').matchAll(/from '(\.[^']+)'/g)) {
          const target = roomOf(resolve(dirname(file), m[1]));
          if (target && target !== room && !allowed.includes(target))
            sideways.push(`${relative(src, file)} -> ${m[1]}`);
        }
      }
    }
    expect(sideways).toEqual([]);
  });
});
