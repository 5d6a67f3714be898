import { defineConfig } from 'vitest/config';

export default defineConfig({
  // Workspace packages export their TypeScript under `source`; tests run in vite's SSR environment, which
  // takes its conditions from `ssr.resolve`, so without it they ran against stale dist builds.
  resolve: { conditions: ['source'] },
  ssr: { resolve: { conditions: ['source'] } },
  test: {
    include: [
      'packages/**/src/**/*.test.ts',
      'packages/compiler/fuzz/**/*.test.ts',
      'apps/**/src/**/*.test.ts',
      'scripts/**/*.test.ts',
    ],
    environment: 'node',
    testTimeout: 60000,
    pool: 'threads',
  },
});
