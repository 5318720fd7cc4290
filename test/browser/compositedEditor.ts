// An editor page for main-thread timing. The shared harness passes --disable-gpu, which makes Chromium
// composite in software: every frame of a WebGL canvas is then read back on the page's main thread, which
// waits for SwiftShader to finish drawing (a 250k-vertex sphere: ~0.5 s a frame on the CPU backend, ~2.3 s
// on the GPU one). That is the test machine's rasteriser, not the editor's work, and a machine with a GPU
// never does it; so these pages keep GPU compositing (on SwiftShader, in the GPU process), where a frame
// costs the main thread only its JavaScript.
import { chromium, type Browser, type Page } from 'playwright-core';
import { afterAll, beforeAll } from 'vitest';
import { CHROMIUM, CHROMIUM_ARGS, editorUrl, READY_TIMEOUT, STEP_TIMEOUT, VIEWPORT, DIST_APP, waitForReady, browserTestsAvailable } from './harness.js';
import { serveStatic, type StaticServer } from './staticServer.js';

export const COMPOSITED_ARGS = CHROMIUM_ARGS.filter((a) => a !== '--disable-gpu');

export interface CompositedEditor { page: Page; errors: string[]; close(): Promise<void> }

/** One server + browser per test file; `open(query)` gives a fresh editor page (its own context). */
export function compositedEditors(): (query?: string) => Promise<CompositedEditor> {
  let server: StaticServer | undefined;
  let browser: Browser | undefined;
  beforeAll(async () => {
    const problem = browserTestsAvailable();
    if (problem) throw new Error(problem);
    server = await serveStatic(DIST_APP);
    browser = await chromium.launch({ executablePath: CHROMIUM, headless: true, args: COMPOSITED_ARGS, timeout: READY_TIMEOUT });
  });
  afterAll(async () => {
    await browser?.close();
    await server?.close();
  });
  return async (query = '') => {
    const context = await browser!.newContext({ viewport: VIEWPORT, deviceScaleFactor: 1 });
    const page = await context.newPage();
    page.setDefaultTimeout(STEP_TIMEOUT);
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
    page.on('console', (m) => { if (m.type() === 'error') errors.push(`console.error: ${m.text()}`); });
    await page.goto(editorUrl(server!.url) + query, { waitUntil: 'load', timeout: READY_TIMEOUT });
    await waitForReady(page);
    return { page, errors, close: () => context.close() };
  };
}

/**
 * Drops a file on the page as a person would (a `drop` event with the File in its DataTransfer). The bytes
 * come over the network (a routed fetch), not through page.evaluate or setInputFiles, which would decode
 * tens of MB of base64 on the page's main thread and spoil the measurement.
 */
export async function dropFile(page: Page, name: string, bytes: Buffer): Promise<void> {
  const url = `/__dropped/${encodeURIComponent(name)}`;
  await page.route(`**${url}`, (route) => route.fulfill({ status: 200, body: bytes, contentType: 'application/octet-stream' }));
  await page.evaluate(async ([u, n]) => {
    const blob = await (await fetch(u)).blob();
    (window as unknown as { __dropFile: File }).__dropFile = new File([blob], n);
  }, [url, name] as const);
  await page.evaluate(() => {
    const file = (window as unknown as { __dropFile: File }).__dropFile;
    const data = new DataTransfer();
    data.items.add(file);
    window.dispatchEvent(new DragEvent('drop', { dataTransfer: data, bubbles: true, cancelable: true }));
  });
}
