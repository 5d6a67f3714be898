import { defineConfig } from '@playwright/test';
import base from './playwright.config';

/**
 * The guide's screenshots (docs/getting-started.md): `npm run docs:screenshots` drives the real editor
 * and writes docs/images/*.png. Not part of `npm test` (tests/docs holds no *.spec.ts).
 */
export default defineConfig({
  ...base,
  testDir: 'tests/docs',
  testMatch: '*.docs.ts',
  timeout: 600_000,
  // 1250 x 812 CSS pixels at a device scale of 0.8: the whole editor at its usual layout in 1000 x 650 PNGs.
  use: { ...base.use, viewport: { width: 1250, height: 812 }, deviceScaleFactor: 0.8 },
});
