import { defineConfig } from '@playwright/test';

/** Browser tests run in the system Chromium (never a downloaded one), with SwiftShader for WebGL2. */
export const CHROMIUM_ARGS = [
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--no-sandbox',
  '--disable-background-networking',
  '--disable-component-update',
  '--no-first-run',
  '--disable-sync',
];

const port = Number(process.env.EDITOR_PORT ?? 5179);

export default defineConfig({
  testDir: 'tests',
  testMatch: '**/*.spec.ts',
  timeout: 120_000,
  expect: { timeout: 20_000, toHaveScreenshot: { maxDiffPixelRatio: 0.002, threshold: 0.1 } },
  workers: 1,
  fullyParallel: false,
  reporter: [['list']],
  snapshotPathTemplate: '{testDir}/{testFileDir}/__screenshots__/{testFileName}/{arg}{ext}',
  use: {
    headless: true,
    viewport: { width: 1440, height: 900 },
    deviceScaleFactor: 1,
    launchOptions: { executablePath: process.env.CHROMIUM_PATH || '/usr/bin/chromium', args: CHROMIUM_ARGS },
    baseURL: `http://127.0.0.1:${port}`,
  },
  // The editor's dev server, for tests/e2e. The render-harness specs (tests/visual, tests/gpu) do not
  // need it: SDF_NO_WEB_SERVER=1 skips it for runs of those alone.
  webServer: process.env.SDF_NO_WEB_SERVER
    ? undefined
    : {
        command: `npx vite apps/editor --host 127.0.0.1 --port ${port} --strictPort --bypass-lock`,
        url: `http://127.0.0.1:${port}`,
        reuseExistingServer: !process.env.CI,
        timeout: 120_000,
      },
});
