// Editor drag benchmark (not a test): a big sphere in Chromium (SwiftShader), one control point dragged by
// the real gizmo, on the GPU and the CPU deformation backends in the same run.
//   npm run bench:editor                                  both backends, 1M and 10M vertices
//   npm run bench:editor -- --backend gpu --vertices 1000000,10000000 --steps 20 --build
//   --dist DIR[,DIR]  serve other builds of the editor (e.g. a copy of dist-app from before a change, then
//                     dist-app): each size and backend runs on each build in turn, in the same run
//   --warm N          first drag a small sphere (20k vertices) N steps in the same page, untimed (default
//                     200; 0 = measure the page's first drag): V8 optimizes a function only after it has run
//                     many times, and a few steps a few seconds apart (SwiftShader's frames at 1M) would
//                     otherwise time three.js's render loop in the interpreter, which no session that has
//                     orbited or dragged for a second does
//   --objects N       the vertices as N spheres side by side in one scene (each vertices/N), all bound to the one
//                     lattice, re-fitted around them all (issue 18: one lattice driving N objects); with
//                     --objects 1,10 each size runs as one sphere and as ten, in the same run
//   --count-gl        also count the WebGL calls per drawn frame (uniform uploads, texture binds, draws), a
//                     count no machine load disturbs, unlike the ms (printed as a last table)
//   --profile FILE    record a CDP CPU profile of the drag steps (FILE.cpuprofile, for DevTools) and print
//                     where the main thread's time went (build with `--minify false` for readable names)
// Per drag step it reports the JS main-thread time from the pointer event to the draw call issued: the
// pointermove handlers (window capture -> window bubble) plus the next frame's work (bringing the edit in +
// renderer.render). The wall time from the mouse move to the next frame is SwiftShader rasterising on the
// CPU and is reported apart. Memory: the retained V8 heap (CDP Runtime.getHeapUsage after a forced GC) at
// each phase end, and the peak
// RSS (VmHWM) of the page's renderer process and of the GPU process (SwiftShader keeps GPU buffers there).
import { execFileSync } from 'node:child_process';
import { existsSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import type { CDPSession } from 'playwright-core';
import { printProfile, type CpuProfile } from './profileSummary.js';
import { chromium, type Browser, type Page } from 'playwright-core';
import { CHROMIUM, CHROMIUM_ARGS, DIST_APP, REPO_ROOT, VIEWPORT, editorUrl, waitForReady } from '../test/browser/harness.js';
import { serveStatic } from '../test/browser/staticServer.js';
import { hook } from '../test/browser/editorDriver.js';

type Vec3 = [number, number, number];
type Backend = 'gpu' | 'cpu';

function option(name: string): string | undefined {
  const i = process.argv.indexOf(`--${name}`);
  return i >= 0 ? process.argv[i + 1] : undefined;
}

function summary(samples: number[]): { median: number; p95: number; max: number; n: number } {
  const s = [...samples].sort((a, b) => a - b);
  const at = (q: number) => s[Math.min(s.length - 1, Math.max(0, Math.ceil(q * s.length) - 1))] ?? NaN;
  return { median: at(0.5), p95: at(0.95), max: s.at(-1) ?? NaN, n: s.length };
}

const MB = 1024 * 1024;

/** Peak RSS (VmHWM, bytes) of this process's descendants whose command line has `--type=<type>`. */
function peakRss(type: string): number {
  const children = new Map<number, number[]>();
  const cmd = new Map<number, string>();
  const hwm = new Map<number, number>();
  for (const name of readdirSync('/proc')) {
    const pid = Number(name);
    if (!Number.isInteger(pid)) continue;
    try {
      const status = readFileSync(`/proc/${pid}/status`, 'utf8');
      const ppid = Number(/PPid:\s+(\d+)/.exec(status)?.[1]);
      hwm.set(pid, Number(/VmHWM:\s+(\d+) kB/.exec(status)?.[1] ?? 0) * 1024);
      cmd.set(pid, readFileSync(`/proc/${pid}/cmdline`, 'utf8'));
      children.set(ppid, [...(children.get(ppid) ?? []), pid]);
    } catch { /* gone */ }
  }
  let peak = 0;
  const walk = (pid: number) => {
    for (const c of children.get(pid) ?? []) {
      if (cmd.get(c)?.includes(`--type=${type}`)) peak = Math.max(peak, hwm.get(c) ?? 0);
      walk(c);
    }
  };
  walk(process.pid);
  return peak;
}

interface Run {
  backend: Backend; vertices: number; loadS: number; steps: number[]; handlers: number[]; edits: number[]; renders: number[]; walls: number[]; drawCalls: number[];
  glCalls: { uniform: number; bindTexture: number; useProgram: number; draw: number }[];
  settleMs: number; heapMB: number; heapPeakMB: number; rendererPeakMB: number; gpuProcessPeakMB: number; active: string;
}

const f = (x: number, d = 2) => x.toFixed(d);

function stepRow(r: Run): string {
  const s = summary(r.steps);
  return `| ${r.active} | ${r.vertices.toLocaleString('en-US')} | ${s.n} | ${f(s.median)} / ${f(s.p95)} / ${f(s.max)} | ${f(summary(r.handlers).median)} / ${f(summary(r.edits).median)} / ${f(summary(r.renders).median)} | ${f(summary(r.drawCalls).median, 0)} | ${f(summary(r.walls).median, 0)} | ${f(r.loadS, 1)} | ${f(r.settleMs, 0)} |`;
}

async function heapMB(page: Page): Promise<number> {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('HeapProfiler.collectGarbage'); // what is retained, not garbage not yet collected
  const usage = await cdp.send('Runtime.getHeapUsage') as { usedSize: number; backingStorageSize?: number };
  await cdp.detach();
  return (usage.usedSize + (usage.backingStorageSize ?? 0)) / MB;
}

/** Vertices of the sphere the warm-up drags: small, so its frames take milliseconds in SwiftShader. */
const WARM_MODEL_VERTICES = 20_000;

async function runOne(browser: Browser, url: string, backend: Backend, vertices: number, steps: number, warm: number, objects = 1): Promise<Run | undefined> {
  const context = await browser.newContext({ viewport: VIEWPORT });
  try {
    const page = await context.newPage();
    page.setDefaultTimeout(600_000);
    if (process.argv.includes('--count-gl')) await page.addInitScript(countGlCalls);
    await page.goto(`${editorUrl(url)}&backend=${backend}`);
    await waitForReady(page);
    const active = await hook(page, 'backend');
    if (warm > 0) {
      await hook(page, 'setModel', 'sphere', { detail: WARM_MODEL_VERTICES });
      if (!(await dragGizmoStepwise(page, warm, undefined, 1))) console.log(`  ${backend}: the warm-up drag found no gizmo handle`);
    }
    const t0 = Date.now();
    await hook(page, 'setModel', 'sphere', { detail: Math.round(vertices / objects) });
    // the other objects beside it, then one lattice around them all
    if (objects > 1) await hook(page, 'addObjects', 'sphere', objects - 1, Math.round(vertices / objects));
    page.on('crash', () => console.log(`  ${backend}: the page crashed`));
    if (objects > 1) await hook(page, 'refitScene');
    // a 10M-vertex model takes longer to build and bind than the tests' ready timeout on a loaded machine
    await page.waitForFunction(() => (window as { __latticework?: { ready?: boolean } }).__latticework?.ready === true,
      undefined, { timeout: 900_000, polling: 250 });
    const loadS = (Date.now() - t0) / 1000;
    const heaps = [await heapMB(page)];
    const info = await hook(page, 'modelInfo');
    const isolated = await page.evaluate(() => globalThis.crossOriginIsolated);
    console.log(`  ${backend}: ${info.vertices.toLocaleString('en-US')} vertices loaded and bound in ${loadS.toFixed(1)} s (backend ${active}, cross-origin isolated: ${isolated}); dragging…`);
    const profileFile = option('profile');
    let cdp: CDPSession | undefined;
    if (profileFile) {
      cdp = await page.context().newCDPSession(page);
      await cdp.send('Profiler.enable');
      await cdp.send('Profiler.setSamplingInterval', { interval: 50 }); // µs: a 1 ms step gets ~20 samples
    }
    const drag = await dragGizmoStepwise(page, steps, cdp);
    if (cdp && profileFile) {
      const file = `${profileFile}-${backend}-${vertices}.cpuprofile`;
      const { profile } = await cdp.send('Profiler.stop') as { profile: CpuProfile };
      writeFileSync(file, JSON.stringify(profile));
      printProfile(profile, drag?.steps.length ?? 0);
      console.log(`  profile: ${file}`);
      await cdp.detach();
    }
    heaps.push(await heapMB(page));
    const settleMs = await hook(page, 'settle'); // the CPU shape once, as an export at edit end does
    heaps.push(await heapMB(page));
    if (!drag) return undefined;
    return {
      backend, vertices: info.vertices, loadS, ...drag, settleMs, heapMB: heaps[0]!, heapPeakMB: Math.max(...heaps),
      rendererPeakMB: peakRss('renderer') / MB, gpuProcessPeakMB: peakRss('gpu-process') / MB, active: objects > 1 ? `${active}, ${objects} objects` : active,
    };
  } finally {
    await context.close();
  }
}

async function main(): Promise<void> {
  const backends = (option('backend') ?? 'gpu,cpu').split(',') as Backend[];
  const sizes = (option('vertices') ?? '1000000,10000000').split(',').map(Number);
  const stepsOption = option('steps');
  const warm = Number(option('warm') ?? 200);
  const objectCounts = (option('objects') ?? '1').split(',').map(Number);
  if (objectCounts.some((n) => !Number.isInteger(n) || n < 1 || n > 100)) throw new Error('bench:editor: --objects takes counts 1..100');
  if (process.argv.includes('--build') || !existsSync(join(DIST_APP, 'index.html'))) {
    console.log('building dist-app (vite build)…');
    execFileSync('npx', ['vite', 'build', '--logLevel', 'warn'], { cwd: REPO_ROOT, stdio: 'inherit' });
  }
  const dists = (option('dist') ?? DIST_APP).split(',').map((d) => resolve(d));
  // cross-origin isolated, as `npm start` serves the editor: performance.now() then counts in 5 µs, not 100 µs
  const servers = await Promise.all(dists.map((d) => serveStatic(d, { isolated: true })));
  const label = (i: number) => (dists.length > 1 ? ` (${dists[i]!.split('/').pop()})` : '');
  const runs: Run[] = [];
  let version = '';
  try {
    for (const vertices of sizes) {
      for (const backend of backends) for (const objects of objectCounts) for (const [d, server] of servers.entries()) {
        // a browser per run: peak RSS per process is per run, and one run's memory never burdens the next
        const browser = await chromium.launch({ executablePath: CHROMIUM, headless: true, args: [...CHROMIUM_ARGS, '--js-flags=--max-old-space-size=8192'] });
        version = browser.version();
        try {
          // SwiftShader shades every vertex of every frame on the CPU (seconds a frame at 1M on the GPU path): few steps
          const steps = stepsOption ? Number(stepsOption) : vertices > 2_000_000 ? 3 : 8;
          const run = await runOne(browser, server.url, backend, vertices, steps, warm, objects);
          if (run) {
            runs.push({ ...run, active: run.active + label(d) });
            console.log(`  ${stepRow(runs.at(-1)!)}`); // as it comes: a later run may not finish
          } else console.log(`  ${backend} ${vertices}: gizmo handle not grabbed`);
        } finally {
          await browser.close();
        }
      }
    }
  } finally {
    for (const server of servers) await server.close();
  }
  console.log(`\nlatticework editor drag — sphere, 4×4×4 Bernstein, one point dragged by the gizmo; Chromium ${version} (SwiftShader); ${warm > 0 ? `after a ${warm}-step warm-up drag on a ${WARM_MODEL_VERTICES.toLocaleString('en-US')}-vertex sphere` : 'the page\'s first drag (no warm-up)'}\n`);
  console.log('| backend | vertices | steps | JS per step median / p95 / max ms | handlers / edit into scene / renderer.render ms (medians) | draw calls | SwiftShader frame wall median ms | load+bind s | CPU shape at edit end ms |');
  console.log('|---|---:|---:|---:|---:|---:|---:|---:|---:|');
  for (const r of runs) {
    console.log(stepRow(r));
  }
  console.log('\n| backend | vertices | V8 heap after load MB | V8 heap max of phase ends MB | renderer peak RSS MB | GPU process peak RSS MB |');
  console.log('|---|---:|---:|---:|---:|---:|');
  for (const r of runs) {
    console.log(`| ${r.active} | ${r.vertices.toLocaleString('en-US')} | ${f(r.heapMB, 0)} | ${f(r.heapPeakMB, 0)} | ${f(r.rendererPeakMB, 0)} | ${f(r.gpuProcessPeakMB, 0)} |`);
  }
  if (runs.some((r) => r.glCalls.length > 0)) {
    console.log('\n| backend | vertices | WebGL calls per frame (median): uniform* / bindTexture / useProgram / draw* |');
    console.log('|---|---:|---:|');
    for (const r of runs) {
      const m = (k: keyof Run['glCalls'][number]) => f(summary(r.glCalls.map((g) => g[k])).median, 0);
      console.log(`| ${r.active} | ${r.vertices.toLocaleString('en-US')} | ${m('uniform')} / ${m('bindTexture')} / ${m('useProgram')} / ${m('draw')} |`);
    }
  }
}

/**
 * Selects the top corner control point, presses on its gizmo's Y arrow and moves the mouse in `steps`
 * increments; after each, waits for the point to move and the frame that brings the edit in to be drawn.
 * Per step: JS ms = pointermove handlers + that frame's main-thread work; wall ms = move -> frame drawn.
 */
async function dragGizmoStepwise(page: Page, steps: number, profiler?: CDPSession, stepPx = 3): Promise<{ steps: number[]; handlers: number[]; edits: number[]; renders: number[]; walls: number[]; drawCalls: number[]; glCalls: Run['glCalls'] } | undefined> {
  const counts = JSON.parse(await hook(page, 'latticeJson')).counts as Vec3;
  const index = (counts[0] - 1) * counts[1] * counts[2] + (counts[1] - 1) * counts[2] + (counts[2] - 1); // top corner
  const [x, y] = await hook(page, 'controlPointToScreen', index);
  await page.mouse.click(x, y);
  if (!(await hook(page, 'selection')).includes(index)) return undefined;
  await page.evaluate(() => {
    if ((window as any).__dragProbe) return; // installed by the warm-up drag
    const probe = { t0: 0, handlerMs: 0 };
    (window as any).__dragProbe = probe;
    window.addEventListener('pointermove', () => { probe.t0 = performance.now(); }, { capture: true });
    window.addEventListener('pointermove', () => { probe.handlerMs = performance.now() - probe.t0; });
  });
  const below = index - counts[2]; // j - 1: the -y neighbour gives the screen direction of +y
  const [bx, by] = await hook(page, 'controlPointToScreen', below);
  const length = Math.hypot(x - bx, y - by) || 1;
  const dir: [number, number] = [(x - bx) / length, (y - by) / length];
  const canvasHeight = (await page.locator('canvas').first().boundingBox())?.height ?? 800;
  for (const along of [0.4, 0.3, 0.5].map((t) => t * (1.9 / 8) * 0.9 * canvasHeight * 0.9)) {
    const start: [number, number] = [x + dir[0] * along, y + dir[1] * along];
    await page.mouse.move(start[0], start[1]);
    await page.mouse.down();
    // profile the steps only (the press selects the handle and starts the drag)
    if (profiler) await profiler.send('Profiler.start');
    const out = { steps: [] as number[], handlers: [] as number[], edits: [] as number[], renders: [] as number[], walls: [] as number[], drawCalls: [] as number[],
      glCalls: [] as Run['glCalls'] };
    let previous = await hook(page, 'controlPoint', index);
    for (let s = 1; s <= steps; s++) {
      const framesBefore = (await hook(page, 'frameTiming')).frames;
      const glBefore = await page.evaluate(() => ({ ...(window as any).__glCalls }));
      const t0 = Date.now();
      await page.mouse.move(start[0] + dir[0] * stepPx * s, start[1] + dir[1] * stepPx * s);
      const moved = await page.waitForFunction(([i, old, f]) => {
        const api = (window as any).__latticework;
        const p = api.controlPoint(i) as number[];
        return p.some((v, c) => v !== old[c]) && api.frameTiming().frames > f;
      }, [index, previous, framesBefore] as const, { timeout: s === 1 ? 5_000 : 600_000, polling: 'raf' }).then(() => true, () => false);
      if (!moved) break;
      out.walls.push(Date.now() - t0);
      const timing = await hook(page, 'frameTiming');
      const handlerMs = await page.evaluate(() => (window as any).__dragProbe.handlerMs as number);
      out.handlers.push(handlerMs);
      out.edits.push(timing.beforeFrameMs);
      out.renders.push(timing.renderMs);
      out.drawCalls.push(timing.drawCalls ?? NaN);
      const glAfter = await page.evaluate(() => ({ ...(window as any).__glCalls }));
      if (glAfter.draw !== undefined) {
        const frames = Math.max(1, timing.frames - framesBefore);
        out.glCalls.push({ uniform: (glAfter.uniform - glBefore.uniform) / frames, bindTexture: (glAfter.bindTexture - glBefore.bindTexture) / frames,
          useProgram: (glAfter.useProgram - glBefore.useProgram) / frames, draw: (glAfter.draw - glBefore.draw) / frames });
      }
      out.steps.push(handlerMs + timing.beforeFrameMs + timing.renderMs);
      previous = await hook(page, 'controlPoint', index);
    }
    await page.mouse.up();
    if (out.steps.length > 0) return out;
    if (profiler) await profiler.send('Profiler.stop');
  }
  return undefined;
}

/** Runs in the page before its scripts: counts WebGL2 calls by kind into window.__glCalls (all contexts). */
function countGlCalls(): void {
  const counts = { uniform: 0, bindTexture: 0, useProgram: 0, draw: 0 };
  (window as any).__glCalls = counts;
  const proto = WebGL2RenderingContext.prototype as any;
  for (const name of Object.getOwnPropertyNames(proto)) {
    const kind = name.startsWith('uniform') ? 'uniform' : name === 'bindTexture' ? 'bindTexture' : name === 'useProgram' ? 'useProgram'
      : name.startsWith('draw') ? 'draw' : null;
    const f = Object.getOwnPropertyDescriptor(proto, name)?.value;
    if (!kind || typeof f !== 'function') continue;
    proto[name] = function (this: unknown, ...args: unknown[]) { counts[kind]++; return f.apply(this, args); };
  }
}

main().catch((error) => {
  console.error(error);
  process.exitCode = 1;
});
