// latticework/web in Chromium: Web Workers give the bytes of one FfdBinding, with shared memory
// (a cross-origin-isolated page: COOP/COEP headers as in vite.config.ts) and without (copies).
import { existsSync } from 'node:fs';
import { chromium, type Browser } from 'playwright-core';
import { createServer, type ViteDevServer } from 'vite';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { CHROMIUM, CHROMIUM_ARGS, REPO_ROOT } from '../browser/harness.js';

const ISOLATION = { 'Cross-Origin-Opener-Policy': 'same-origin', 'Cross-Origin-Embedder-Policy': 'require-corp' };

describe.skipIf(!existsSync(CHROMIUM))('WebParallelEvaluator in Chromium', () => {
  let browser: Browser;
  beforeAll(async () => { browser = await chromium.launch({ executablePath: CHROMIUM, headless: true, args: CHROMIUM_ARGS }); });
  afterAll(async () => { await browser?.close(); });

  for (const isolated of [true, false]) {
    it(`${isolated ? 'with COOP/COEP: shared memory' : 'without COOP/COEP: copies'}; bit-identical to one binding`, async () => {
      const server: ViteDevServer = await createServer({
        configFile: false, root: REPO_ROOT, logLevel: 'error',
        server: { host: '127.0.0.1', port: 0, headers: isolated ? ISOLATION : {} },
      });
      await server.listen();
      try {
        const page = await browser.newPage();
        const errors: string[] = [];
        page.on('pageerror', (e) => errors.push(e.message));
        await page.goto(`${server.resolvedUrls!.local[0]}test/web/parallelPage.html`, { timeout: 90_000 });
        await page.waitForFunction(() => (window as unknown as { __result?: unknown }).__result !== undefined, undefined, { timeout: 90_000 });
        const result = await page.evaluate(() => (window as unknown as { __result: Promise<unknown> }).__result) as { sharesMemory: boolean; results: string[]; error?: string };
        expect(result.error).toBeUndefined();
        expect(result.sharesMemory).toBe(isolated);
        expect(result.results).toEqual([
          'bernstein keep f64: identical', 'bspline extend f32: identical', 'catmull-rom keep f32: identical', 'linear extend f64: identical',
        ]);
        expect(errors).toEqual([]);
      } finally {
        await server.close();
      }
    }, 180_000);
  }
});
