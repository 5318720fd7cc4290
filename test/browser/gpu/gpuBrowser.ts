import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import { existsSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { build } from 'esbuild';
import { chromium, type Browser, type Page } from 'playwright-core';

const HERE = dirname(fileURLToPath(import.meta.url));
export const CHROMIUM = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';
/** The editor harness's flags (test/browser/harness.ts), copied: software WebGL2 through SwiftShader. */
const ARGS = [
  '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--no-sandbox', '--disable-gpu',
  '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run',
  '--disable-background-timer-throttling', '--disable-renderer-backgrounding', '--disable-backgrounding-occluded-windows',
];

export interface GpuPage {
  page: Page;
  errors: string[];
  close(): Promise<void>;
}

export function gpuBrowserMissing(): string | undefined {
  return existsSync(CHROMIUM) ? undefined : `no Chromium at ${CHROMIUM} (set CHROMIUM_PATH)`;
}

/**
 * The GPU tests' own page: test/browser/gpu/page.ts bundled by esbuild (three.js and the backend in one
 * module), served from memory on 127.0.0.1, opened in a fresh headless Chromium profile.
 */
export async function openGpuPage(viewport = { width: 640, height: 360 }): Promise<GpuPage> {
  const bundle = await build({
    entryPoints: [join(HERE, 'page.ts')], bundle: true, format: 'esm', platform: 'browser', target: 'es2022',
    write: false, logLevel: 'silent',
  });
  const js = bundle.outputFiles[0]!.contents;
  const html = '<!doctype html><meta charset="utf-8"><title>latticework gpu</title>'
    + '<style>body{margin:0;background:#222}canvas{display:inline-block}</style><script type="module" src="/page.js"></script>';
  const server: Server = createServer((request, response) => {
    if (request.url === '/page.js') response.writeHead(200, { 'content-type': 'text/javascript' }).end(js);
    else response.writeHead(200, { 'content-type': 'text/html' }).end(html);
  });
  await new Promise<void>((ok) => server.listen(0, '127.0.0.1', ok));
  const { port } = server.address() as AddressInfo;
  const profile = mkdtempSync(join(tmpdir(), 'latticework-gpu-'));
  let browser: Browser | undefined;
  try {
    const context = await chromium.launchPersistentContext(profile, { executablePath: CHROMIUM, headless: true, args: ARGS, viewport, deviceScaleFactor: 1, timeout: 90_000 });
    browser = context.browser() ?? undefined;
    const page = context.pages()[0] ?? await context.newPage();
    page.setDefaultTimeout(120_000);
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
    page.on('console', (m) => { if (m.type() === 'error') errors.push(`console.error: ${m.text()}`); });
    await page.goto(`http://127.0.0.1:${port}/`, { waitUntil: 'load' });
    await page.waitForFunction(() => (window as { __gpu?: unknown }).__gpu !== undefined, undefined, { timeout: 60_000 });
    return {
      page, errors,
      close: async () => {
        await context.close();
        await new Promise<void>((ok) => { server.closeAllConnections(); server.close(() => ok()); });
        rmSync(profile, { recursive: true, force: true });
      },
    };
  } catch (e) {
    await browser?.close();
    server.close();
    rmSync(profile, { recursive: true, force: true });
    throw e;
  }
}
