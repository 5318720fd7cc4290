// Editor drag benchmark (not a test): a 1M-vertex sphere in Chromium, one control point dragged in ~30
// steps, per-step deformation time (positions + normals) as measured inside the page.
//   npm run bench:editor            (builds dist-app with `vite build` first if it is missing)
//   npm run bench:editor -- --build  (always rebuild)   --vertices N   --steps N
import { execFileSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { chromium, type Page } from 'playwright-core';
import { CHROMIUM, CHROMIUM_ARGS, DIST_APP, REPO_ROOT, VIEWPORT, editorUrl, waitForReady } from '../test/browser/harness.js';
import { serveStatic } from '../test/browser/staticServer.js';
import { hook } from '../test/browser/editorDriver.js';

type Vec3 = [number, number, number];

function option(name: string, fallback: number): number {
  const i = process.argv.indexOf(`--${name}`);
  return i >= 0 ? Number(process.argv[i + 1]) : fallback;
}

function summary(samples: number[]): { median: number; p95: number; max: number; n: number } {
  const s = [...samples].sort((a, b) => a - b);
  const at = (q: number) => s[Math.min(s.length - 1, Math.max(0, Math.ceil(q * s.length) - 1))] ?? NaN;
  return { median: at(0.5), p95: at(0.95), max: s.at(-1) ?? NaN, n: s.length };
}

async function main(): Promise<void> {
  const vertices = option('vertices', 1_000_000);
  const steps = option('steps', 30);
  if (process.argv.includes('--build') || !existsSync(join(DIST_APP, 'index.html'))) {
    console.log('building dist-app (vite build)…');
    execFileSync('npx', ['vite', 'build', '--logLevel', 'warn'], { cwd: REPO_ROOT, stdio: 'inherit' });
  }
  const server = await serveStatic(DIST_APP);
  const browser = await chromium.launch({ executablePath: CHROMIUM, headless: true, args: CHROMIUM_ARGS });
  try {
    const page: Page = await browser.newPage({ viewport: VIEWPORT });
    page.setDefaultTimeout(300_000);
    await page.goto(editorUrl(server.url));
    await waitForReady(page);
    const loadStart = Date.now();
    console.log(`loading a ${vertices.toLocaleString('en-US')}-vertex sphere…`);
    await hook(page, 'setModel', 'sphere', { detail: vertices });
    await waitForReady(page);
    const loadSeconds = (Date.now() - loadStart) / 1000;
    const info = await hook(page, 'modelInfo');

    console.log(`loaded in ${loadSeconds.toFixed(1)} s; dragging on the gizmo…`);
    // Real mouse on the gizmo arrow: each step is one pointer move, deformed on the next frame.
    const gizmo = await dragGizmoStepwise(page, steps);
    // The hook: each call deforms synchronously and returns the core ms.
    console.log(gizmo ? `gizmo: ${gizmo.updateMs.length} steps` : 'gizmo handle not grabbed');
    const direct: number[] = [];
    for (let s = 0; s < steps; s++) direct.push(await hook(page, 'moveControlPoints', [21], [0.01, 0.005, -0.004]));

    const rows = [
      ['gizmo drag (stats().lastUpdateMs)', gizmo ? summary(gizmo.updateMs) : undefined],
      ['gizmo drag (move → next frame, wall)', gizmo ? summary(gizmo.frameMs) : undefined],
      ['moveControlPoints (return value)', summary(direct)],
    ] as const;
    console.log(`\nlatticework editor drag — ${info.vertices.toLocaleString('en-US')} vertices, ${info.meshes} mesh(es), ` +
      `model load ${loadSeconds.toFixed(1)} s, Chromium ${browser.version()} (SwiftShader)\n`);
    console.log('| path | steps | median ms | p95 ms | max ms |');
    console.log('|---|---:|---:|---:|---:|');
    for (const [label, s] of rows) {
      if (!s) console.log(`| ${label} | gizmo handle not grabbed | | | |`);
      else console.log(`| ${label} | ${s.n} | ${s.median.toFixed(2)} | ${s.p95.toFixed(2)} | ${s.max.toFixed(2)} |`);
    }
  } finally {
    await browser.close();
    await server.close();
  }
}

/**
 * Selects an outer control point, presses on its gizmo's Y (vertical-ish) arrow and moves the mouse in
 * `steps` increments, waiting after each for the point to move and a frame to be drawn. Returns
 * per-step stats().lastUpdateMs and move-to-frame wall ms, or undefined when the handle was not grabbed.
 */
async function dragGizmoStepwise(page: Page, steps: number): Promise<{ updateMs: number[]; frameMs: number[] } | undefined> {
  const counts = JSON.parse(await hook(page, 'latticeJson')).counts as Vec3;
  const index = (counts[0] - 1) * counts[1] * counts[2] + (counts[1] - 1) * counts[2] + (counts[2] - 1); // top corner
  const [x, y] = await hook(page, 'controlPointToScreen', index);
  await page.mouse.click(x, y);
  if (!(await hook(page, 'selection')).includes(index)) return undefined;
  const below = index - counts[2]; // j - 1: the -y neighbour gives the screen direction of +y
  const [bx, by] = await hook(page, 'controlPointToScreen', below);
  const length = Math.hypot(x - bx, y - by) || 1;
  const dir: [number, number] = [(x - bx) / length, (y - by) / length];
  const canvasHeight = (await page.locator('canvas').first().boundingBox())?.height ?? 800;
  for (const along of [0.4, 0.3, 0.5].map((t) => t * (1.9 / 8) * 0.9 * canvasHeight * 0.9)) {
    const start: [number, number] = [x + dir[0] * along, y + dir[1] * along];
    await page.mouse.move(start[0], start[1]);
    await page.mouse.down();
    const updateMs: number[] = [];
    const frameMs: number[] = [];
    let previous = await hook(page, 'controlPoint', index);
    for (let s = 1; s <= steps; s++) {
      const t0 = Date.now();
      await page.mouse.move(start[0] + dir[0] * 3 * s, start[1] + dir[1] * 3 * s);
      const moved = await page.waitForFunction(([i, old]) => {
        const p = (window as any).__latticework.controlPoint(i) as number[];
        return p.some((v, c) => v !== old[c]);
      }, [index, previous] as const, { timeout: s === 1 ? 5_000 : 120_000, polling: 'raf' }).then(() => true, () => false);
      if (!moved) break;
      // The rAF loop deforms and renders in the same frame; one more frame guarantees both happened.
      await page.evaluate(() => new Promise<void>((ok) => requestAnimationFrame(() => ok())));
      frameMs.push(Date.now() - t0);
      updateMs.push((await hook(page, 'stats')).lastUpdateMs);
      previous = await hook(page, 'controlPoint', index);
    }
    await page.mouse.up();
    if (updateMs.length > 0) return { updateMs, frameMs };
  }
  return undefined;
}

main().catch((error) => {
  console.error(error);
  process.exitCode = 1;
});
