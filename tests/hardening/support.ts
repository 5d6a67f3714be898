import { mkdirSync } from 'node:fs';
import type { Page } from '@playwright/test';
import { expect } from '../fixtures';

/**
 * Helpers shared by the hardening specs: killing a page the way a crash does, recording the
 * document as it changes, and screenshots of the states these specs produce (for review; they are
 * written to tmp/hardening/shots/, not compared).
 */

type H = {
  store: { getState(): { doc: unknown }; subscribe(fn: (s: { doc: unknown }) => void): () => void };
  editor: { autosave: { state: { getState(): { status: string } } } };
  renderer: {
    stats: { frames: number; scale: number; frameTimeMs: number | null };
    getOptions(): Record<string, unknown>;
  } | null;
};
export const handle = (w: Window) => (w as unknown as { __sdfgraph: H }).__sdfgraph;

/**
 * Kills the page's renderer process (CDP Page.crash): no pagehide, no unload, no last autosave,
 * exactly what a tab crash does. Storage the browser process already holds survives.
 */
export async function crashPage(page: Page): Promise<void> {
  const cdp = await page.context().newCDPSession(page);
  const crashed = page.waitForEvent('crash');
  // The reply never comes: the target is gone.
  void cdp.send('Page.crash').catch(() => {});
  await crashed;
}

/** Starts recording [Date.now(), document JSON] for every document change of the page. */
export async function recordDocs(page: Page): Promise<void> {
  await page.evaluate(() => {
    const w = window as unknown as { __docTimeline: [number, string][]; __sdfgraph: H };
    w.__docTimeline = [[Date.now(), JSON.stringify(w.__sdfgraph.store.getState().doc)]];
    w.__sdfgraph.store.subscribe((s) => w.__docTimeline.push([Date.now(), JSON.stringify(s.doc)]));
  });
}

/** The recorded documents and the page's clock now (read just before a crash). */
export async function docTimeline(page: Page): Promise<{ now: number; entries: [number, string][] }> {
  return page.evaluate(() => ({
    now: Date.now(),
    entries: (window as unknown as { __docTimeline: [number, string][] }).__docTimeline,
  }));
}

/** Waits until the autosave reports every change saved. */
export async function waitSaved(page: Page): Promise<void> {
  await expect(page.getByTestId('save-status')).toHaveAttribute('data-status', 'saved');
}

/** A review screenshot of the whole window (1440 x 900). */
export async function shot(page: Page, name: string): Promise<void> {
  mkdirSync('test-results/hardening', { recursive: true });
  await page.screenshot({ path: `tmp/hardening/shots/${name}.png` });
}
