// Weight-paint benchmark (not a test): a big sphere in Chromium (SwiftShader), the weight brush dragged
// across it by the mouse, per pointer move the main thread's brush update (BVH pick, sphere query, brush,
// marking the touched runs of the weight attribute for upload) and the frame after it.
//   npm run bench:paint                      CPU and GPU backends, 1M vertices
//   npm run bench:paint -- --vertices 200000,1000000 --backend cpu --moves 30 --build
// "handlers" is the pointermove handlers (window capture -> bubble: the brush's dab runs there); "dab" the
// brush's own ms (PaintRoom.lastDabMs); "frame" the next frame's main-thread work (edit in + render call).
// The stroke's end (binding the weights in: a rebind and a full evaluation, once per stroke) is apart.
import { execFileSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { chromium, type Page } from 'playwright-core';
import { CHROMIUM, CHROMIUM_ARGS, DIST_APP, REPO_ROOT, VIEWPORT, editorUrl, waitForReady } from '../test/browser/harness.js';
import { serveStatic } from '../test/browser/staticServer.js';
import { hook } from '../test/browser/editorDriver.js';

function option(name: string): string | undefined {
  const i = process.argv.indexOf(`--${name}`);
  return i >= 0 ? process.argv[i + 1] : undefined;
}

const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)] ?? NaN;
const p95 = (xs: number[]) => { const s = [...xs].sort((a, b) => a - b); return s[Math.min(s.length - 1, Math.ceil(0.95 * s.length) - 1)] ?? NaN; };
const f = (x: number, d = 2) => x.toFixed(d);

async function stroke(page: Page, moves: number, warm: number): Promise<{ handlers: number[]; dabs: number[]; frames: number[]; endMs: number; endWallMs: number }> {
  // (evaluate waits for a busy page; a locator gives up after 30 s)
  const r = await page.evaluate(() => document.querySelector('canvas')!.getBoundingClientRect().toJSON() as { x: number; y: number; width: number; height: number });
  const cx = r.x + r.width / 2 - 60, cy = r.y + r.height / 2;
  await page.evaluate(() => {
    if ((window as any).__paintProbe) return;
    const probe = { t0: 0, handlerMs: 0 };
    (window as any).__paintProbe = probe;
    window.addEventListener('pointermove', () => { probe.t0 = performance.now(); }, { capture: true });
    window.addEventListener('pointermove', () => { probe.handlerMs = performance.now() - probe.t0; });
  });
  await page.mouse.move(cx, cy);
  await page.mouse.down();
  const out = { handlers: [] as number[], dabs: [] as number[], frames: [] as number[], endMs: 0, endWallMs: 0 };
  for (let s = 1; s <= warm + moves; s++) {
    const before = (await hook(page, 'frameTiming')).frames;
    await page.mouse.move(cx + 4 * s, cy + (s % 2 ? 3 : -3));
    await page.waitForFunction((n) => (window as any).__latticework.frameTiming().frames > n, before, { polling: 'raf', timeout: 600_000 });
    if (s <= warm) continue;
    const timing = await hook(page, 'frameTiming');
    out.handlers.push(await page.evaluate(() => (window as any).__paintProbe.handlerMs as number));
    out.dabs.push((await hook(page, 'paint', { values: false })).lastDabMs);
    out.frames.push(timing.beforeFrameMs + timing.renderMs);
  }
  const t0 = Date.now();
  await page.mouse.up();
  await page.waitForFunction(() => (window as any).__latticework.undoLabel() === 'Paint weights', undefined, { timeout: 600_000 });
  out.endMs = (await hook(page, 'paint', { values: false })).lastStrokeEndMs;
  out.endWallMs = Date.now() - t0;
  return out;
}

async function main(): Promise<void> {
  const sizes = (option('vertices') ?? '1000000').split(',').map(Number);
  const backends = (option('backend') ?? 'cpu,gpu').split(',') as ('cpu' | 'gpu')[];
  const moves = Number(option('moves') ?? 20);
  if (process.argv.includes('--build') || !existsSync(join(DIST_APP, 'index.html'))) {
    execFileSync('npx', ['vite', 'build', '--logLevel', 'warn'], { cwd: REPO_ROOT, stdio: 'inherit' });
  }
  const server = await serveStatic(DIST_APP, { isolated: true });
  const rows: string[] = [];
  let version = '';
  try {
    for (const vertices of sizes) for (const backend of backends) {
      const browser = await chromium.launch({ executablePath: CHROMIUM, headless: true, args: [...CHROMIUM_ARGS, '--js-flags=--max-old-space-size=8192'] });
      version = browser.version();
      try {
        const page = await (await browser.newContext({ viewport: VIEWPORT })).newPage();
        await page.goto(`${editorUrl(server.url)}&backend=${backend}`, { waitUntil: 'load' });
        await waitForReady(page);
        const t0 = Date.now();
        await hook(page, 'setModel', 'sphere', { detail: vertices });
        const real = (await hook(page, 'modelInfo')).vertices;
        await page.evaluate(() => (window as any).__latticework.setPaint(true, { mode: 'subtract', strength: 0.5, radius: 40, curve: 'smooth' }));
        const loadS = (Date.now() - t0) / 1000;
        const r = await stroke(page, moves, 5);
        const row = `| ${await hook(page, 'backend')} | ${real.toLocaleString('en-US')} | ${r.handlers.length} | ${f(median(r.handlers))} / ${f(p95(r.handlers))} / ${f(Math.max(...r.handlers))} | ${f(median(r.dabs))} | ${f(median(r.frames))} | ${f(r.endMs, 0)} / ${f(r.endWallMs / 1000, 1)} | ${f(loadS, 1)} |`;
        console.log(`  ${row}`);
        rows.push(row);
      } finally {
        await browser.close();
      }
    }
  } finally {
    await server.close();
  }
  console.log(`\nlatticework weight paint — sphere, 4×4×4 lattice, brush radius 40 px (subtract, smooth falloff), one stroke of pointer moves 4 px apart after 5 untimed; Chromium ${version} (SwiftShader)\n`);
  console.log('| backend | vertices | moves | brush update per pointer move (handlers) median / p95 / max ms | dab ms median | next frame main-thread ms median | stroke end: main-thread ms (bind weights, evaluate, undo step) / wall to the step s | load s |');
  console.log('|---|---:|---:|---:|---:|---:|---:|---:|');
  for (const row of rows) console.log(row);
}

main().catch((error) => {
  console.error(error);
  process.exitCode = 1;
});
