// The production page carries no test hook: window.__latticework lives in its own chunk, fetched only
// when the URL asks for it (?testHook, as every other browser test and the drag benchmark do).
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it, vi } from 'vitest';
import { DIST_APP, READY_TIMEOUT, VIEWPORT, screenshot, startEditorHarness, type EditorHarness } from './harness.js';
import { decodePng, pixelStats } from './png.js';

vi.setConfig({ testTimeout: 180_000, hookTimeout: 180_000 });

let harness: EditorHarness;
beforeAll(async () => { harness = await startEditorHarness(); });
afterAll(async () => { await harness?.close(); });

describe('production bundle', () => {
  it('the entry chunk has no test hook; the hook chunk exists for ?testHook', () => {
    const js = readdirSync(join(DIST_APP, 'assets')).filter((f) => f.endsWith('.js'));
    const entry = readFileSync(join(DIST_APP, 'index.html'), 'utf8').match(/src="\/assets\/([^"]+\.js)"/)?.[1];
    expect(entry, 'index.html names its entry chunk').toBeDefined();
    const text = readFileSync(join(DIST_APP, 'assets', entry!), 'utf8');
    expect(text).not.toContain('__latticework');
    expect(text).not.toContain('controlPointToScreen');
    expect(js.some((f) => f !== entry && readFileSync(join(DIST_APP, 'assets', f), 'utf8').includes('__latticework'))).toBe(true);
  });

  it('the page opened without ?testHook starts, renders and never fetches the hook', async () => {
    const context = await harness.browser.newContext({ viewport: VIEWPORT, deviceScaleFactor: 1 });
    try {
      const page = await context.newPage();
      const requested: string[] = [];
      const errors: string[] = [];
      page.on('request', (r) => requested.push(new URL(r.url()).pathname));
      page.on('pageerror', (e) => errors.push(e.message));
      await page.goto(harness.url, { waitUntil: 'load', timeout: READY_TIMEOUT });
      await page.waitForFunction(() => /64 control points/.test(document.getElementById('stats')?.textContent ?? ''),
        undefined, { timeout: READY_TIMEOUT, polling: 200 });
      expect(await page.evaluate(() => typeof (window as { __latticework?: unknown }).__latticework)).toBe('undefined');
      expect(requested.filter((p) => /testHook/.test(p))).toEqual([]);
      expect(pixelStats(decodePng(await screenshot(page, '11-production-no-hook'))).fraction).toBeGreaterThan(0.03);
      expect(errors).toEqual([]);
    } finally {
      await context.close();
    }
  });
});
