import { existsSync, mkdirSync, writeFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium, type Browser, type BrowserContext, type Page } from 'playwright-core';
import { afterAll, beforeAll, expect } from 'vitest';
import { serveStatic, type StaticServer } from './staticServer.js';

export const REPO_ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
export const DIST_APP = join(REPO_ROOT, 'dist-app');
export const SCREENSHOTS = join(REPO_ROOT, 'test-results/screenshots');
export const FIXTURES = join(REPO_ROOT, 'test/fixtures');
export const CHROMIUM = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';

/** Generous: the suite must hold on a loaded 2-core machine with software WebGL (SwiftShader). */
export const READY_TIMEOUT = 90_000;
export const STEP_TIMEOUT = 30_000;

export const CHROMIUM_ARGS = [
  '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--no-sandbox', '--disable-gpu',
  '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run',
  // A throttled background tab would stall requestAnimationFrame and with it the editor's updates.
  '--disable-background-timer-throttling', '--disable-renderer-backgrounding', '--disable-backgrounding-occluded-windows',
];

export const VIEWPORT = { width: 1280, height: 800 };

/** The editor page with its test hook (window.__latticework), which the app loads only when asked. */
export function editorUrl(serverUrl: string): string {
  return `${serverUrl}?testHook`;
}

/** One server + one browser per test file; each test gets its own context (fresh, isolated IndexedDB). */
export interface EditorHarness {
  url: string;
  browser: Browser;
  /** Opens the editor in a new context and waits for window.__latticework.ready. */
  open(options?: { context?: BrowserContext }): Promise<EditorPage>;
  close(): Promise<void>;
}

export interface EditorPage {
  page: Page;
  context: BrowserContext;
  /** Uncaught page errors and console errors seen so far (an editor that logs errors is suspicious). */
  errors: string[];
  close(): Promise<void>;
}

export function browserTestsAvailable(): string | undefined {
  if (!existsSync(CHROMIUM)) return `no Chromium at ${CHROMIUM} (apt-get install -y chromium, or set CHROMIUM_PATH)`;
  if (!existsSync(join(DIST_APP, 'index.html'))) return `no ${DIST_APP}/index.html: run \`npm run build\` first`;
  return undefined;
}

export async function startEditorHarness(): Promise<EditorHarness> {
  const problem = browserTestsAvailable();
  if (problem) throw new Error(problem);
  const server: StaticServer = await serveStatic(DIST_APP);
  const browser = await chromium.launch({ executablePath: CHROMIUM, headless: true, args: CHROMIUM_ARGS, timeout: READY_TIMEOUT });
  const open = async (options: { context?: BrowserContext } = {}): Promise<EditorPage> => {
    const context = options.context ?? await browser.newContext({ viewport: VIEWPORT, acceptDownloads: true, deviceScaleFactor: 1 });
    const page = await context.newPage();
    page.setDefaultTimeout(STEP_TIMEOUT);
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
    page.on('console', (m) => { if (m.type() === 'error') errors.push(`console.error: ${m.text()}`); });
    await page.goto(editorUrl(server.url), { waitUntil: 'load', timeout: READY_TIMEOUT });
    await waitForReady(page);
    return { page, context, errors, close: () => (options.context ? page.close() : context.close()) };
  };
  return {
    url: server.url,
    browser,
    open,
    close: async () => {
      await browser.close();
      await server.close();
    },
  };
}

export async function waitForReady(page: Page): Promise<void> {
  await page.waitForFunction(() => (window as { __latticework?: { ready?: boolean } }).__latticework?.ready === true,
    undefined, { timeout: READY_TIMEOUT, polling: 100 });
}

/** Saves test-results/screenshots/<scenario>.png and returns the PNG bytes. */
export async function screenshot(page: Page, scenario: string): Promise<Buffer> {
  mkdirSync(SCREENSHOTS, { recursive: true });
  // Two animation frames so the last change has been rendered before we capture.
  await page.evaluate(() => new Promise<void>((ok) => requestAnimationFrame(() => requestAnimationFrame(() => ok()))));
  const png = await page.screenshot({ fullPage: false });
  writeFileSync(join(SCREENSHOTS, `${scenario}.png`), png);
  return png;
}

/**
 * One harness for the calling test file (started before its tests, closed after them) and the
 * per-scenario runner: a fresh editor page each time, failing the scenario on uncaught page errors.
 */
export function editorPerScenario(): (run: (editor: EditorPage) => Promise<void>) => Promise<void> {
  let harness: EditorHarness | undefined;
  beforeAll(async () => { harness = await startEditorHarness(); });
  afterAll(async () => { await harness?.close(); });
  return async (run) => {
    const editor = await harness!.open();
    try {
      await run(editor);
      expect(editor.errors.filter((e) => e.startsWith('pageerror')), 'uncaught page errors').toEqual([]);
    } finally {
      await editor.close();
    }
  };
}
