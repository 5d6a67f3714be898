import { existsSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
// @ts-expect-error: a plain ES module script without types
import { builtPackages } from './buildState.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');

describe('builtPackages', () => {
  it('lists package folders, once each, also where a reference names a config file', () => {
    const packages: string[] = builtPackages(root);
    // The root tsconfig references packages/compiler/tsconfig.support.json besides packages/compiler.
    expect(packages.filter((p) => p === 'packages/compiler')).toHaveLength(1);
    expect(packages.filter((p) => !existsSync(join(root, p, 'package.json')))).toEqual([]);
  });
});
