import { readFileSync, rmSync } from 'node:fs';
import { join } from 'node:path';
import { build, preview, type PreviewServer } from 'vite';
import { expect, openEditor, test } from '../fixtures';

/**
 * The built app (vite build, as deployed) keeps the Content-Security-Policy, has no inline script,
 * and runs under that policy without a single violation; an inline script injected into it is
 * refused, so the policy is enforced, not only declared.
 */

const root = 'apps/editor';
const outDir = join(process.cwd(), 'test-results', 'hardening-build');
const port = 5186;

test.describe.configure({ timeout: 300_000 });

let server: PreviewServer | null = null;
test.afterAll(async () => {
  await server?.close();
  rmSync(outDir, { recursive: true, force: true });
});

test('the built editor declares and enforces a CSP with no inline script', async ({ page, consoleErrors }) => {
  await build({
    root,
    configFile: join(root, 'vite.config.ts'),
    logLevel: 'warn',
    build: { outDir, emptyOutDir: true },
  });
  const html = readFileSync(join(outDir, 'index.html'), 'utf8');
  const meta = /<meta\s+http-equiv="Content-Security-Policy"\s+content="([^"]+)"/.exec(html);
  expect(meta, 'CSP meta in the built index.html').not.toBeNull();
  const scriptSrc = /script-src ([^;]+)/.exec(meta![1])![1].trim();
  expect(scriptSrc).toBe("'self'");
  const scripts = [...html.matchAll(/<script\b([^>]*)>([\s\S]*?)<\/script>/g)];
  expect(scripts.length).toBeGreaterThan(0);
  for (const [, attrs, body] of scripts) {
    expect(attrs, 'every script is a file').toMatch(/\bsrc=/);
    expect(body.trim()).toBe('');
  }

  server = await preview({
    root,
    configFile: join(root, 'vite.config.ts'),
    logLevel: 'warn',
    build: { outDir },
    preview: { port, strictPort: true, host: '127.0.0.1' },
  });
  await page.addInitScript(() => {
    const w = window as unknown as { __csp: string[] };
    w.__csp = [];
    document.addEventListener('securitypolicyviolation', (e) => w.__csp.push(`${e.violatedDirective} ${e.blockedURI}`));
  });
  await openEditor(page, `http://127.0.0.1:${port}/`);
  expect(await page.evaluate(() => (window as unknown as { __csp: string[] }).__csp)).toEqual([]);

  const ran = await page.evaluate(async () => {
    const s = document.createElement('script');
    s.textContent = 'window.__inline = true';
    document.body.append(s);
    await new Promise((r) => setTimeout(r, 100));
    return {
      inline: (window as unknown as { __inline?: boolean }).__inline ?? false,
      csp: (window as unknown as { __csp: string[] }).__csp,
    };
  });
  expect(ran).toEqual({ inline: false, csp: ['script-src-elem inline'] });
  // The browser's report of that refusal is the one console error this test expects.
  const refused = consoleErrors.findIndex((m) => /inline script violates|Refused to execute inline script/.test(m));
  expect(refused).toBeGreaterThanOrEqual(0);
  consoleErrors.splice(refused, 1);
});
