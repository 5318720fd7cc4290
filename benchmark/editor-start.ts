// The editor's start: navigation -> first frame of the default teapot, in headless Chromium with SwiftShader
// (the browser tests' flags), on a fresh context each run (empty IndexedDB: no autosave to restore).
// The page marks `lw:first-frame` after its first renderer.render (session start-up); the other columns are
// the navigation timeline and the script bytes the page fetched before that mark.
//   npx vite build && npm run bench:start -- [--runs 5] [--backend gpu|cpu] [--profile]
import { chromium } from 'playwright-core';
import { CHROMIUM, CHROMIUM_ARGS, DIST_APP, VIEWPORT } from '../test/browser/harness.js';
import { serveStatic } from '../test/browser/staticServer.js';
import { printProfile, type CpuProfile } from './profileSummary.js';

function arg(name: string, fallback: string): string {
  const i = process.argv.indexOf(`--${name}`);
  return i >= 0 && process.argv[i + 1] ? process.argv[i + 1]! : fallback;
}
const runs = Math.min(50, Math.max(1, Number(arg('runs', '5')) || 5));
const backend = arg('backend', 'gpu');
const profile = process.argv.includes('--profile'); // a CDP CPU profile of the last run (build with --minify false for names)

interface Run { firstFrame: number; dcl: number; load: number; scriptKB: number; marks: string }

const median = (v: number[]): number => { const s = [...v].sort((a, b) => a - b); return s[Math.floor(s.length / 2)]!; };

// --dist a,b: several builds, their runs interleaved (a before/after comparison on a shared machine), the
// order turned round every run (the second of a pair came out slower or faster as the load moved)
const dists = arg('dist', DIST_APP).split(',');
const servers = await Promise.all(dists.map((d) => serveStatic(d)));
const browser = await chromium.launch({ executablePath: CHROMIUM, headless: true, args: CHROMIUM_ARGS });
const out: Run[][] = dists.map(() => []);
try {
  const order = dists.map((_, d) => d);
  for (let r = 0; r < runs; r++) for (const d of r % 2 ? [...order].reverse() : order) {
    const server = servers[d]!;
    const context = await browser.newContext({ viewport: VIEWPORT, deviceScaleFactor: 1 });
    const page = await context.newPage();
    const cdp = profile && r === runs - 1 && d === dists.length - 1 ? await context.newCDPSession(page) : undefined;
    if (cdp) { await cdp.send('Profiler.enable'); await cdp.send('Profiler.setSamplingInterval', { interval: 200 }); await cdp.send('Profiler.start'); }
    await page.goto(`${server.url}?backend=${backend}`, { waitUntil: 'commit' });
    await page.waitForFunction(() => performance.getEntriesByName('lw:first-frame').length > 0, undefined, { timeout: 120_000, polling: 50 });
    out[d]!.push(await page.evaluate(() => {
      const ff = performance.getEntriesByName('lw:first-frame')[0]!.startTime;
      const nav = performance.getEntriesByType('navigation')[0] as PerformanceNavigationTiming;
      const scripts = (performance.getEntriesByType('resource') as PerformanceResourceTiming[])
        .filter((e) => e.initiatorType === 'script' || e.name.endsWith('.js')).filter((e) => e.startTime < ff);
      const marks = performance.getEntriesByType('mark').map((m) => `${m.name.replace(/^lw:/, '')} ${m.startTime.toFixed(0)}`).join(', ');
      return { firstFrame: ff, dcl: nav.domContentLoadedEventEnd, load: nav.loadEventEnd, scriptKB: scripts.reduce((s, e) => s + e.decodedBodySize, 0) / 1024, marks };
    }));
    if (cdp) printProfile((await cdp.send('Profiler.stop')).profile as CpuProfile, 1, 60);
    await context.close();
  }
} finally {
  await browser.close();
  await Promise.all(servers.map((s) => s.close()));
}
out.forEach((runsOf, d) => {
console.log(`\n${dists[d]}\n| run | first frame ms | DOMContentLoaded ms | load ms | script KB before it | marks (ms) |\n| --- | ---: | ---: | ---: | ---: | --- |`);
runsOf.forEach((o, i) => console.log(`| ${i + 1} | ${o.firstFrame.toFixed(0)} | ${o.dcl.toFixed(0)} | ${o.load.toFixed(0)} | ${o.scriptKB.toFixed(0)} | ${o.marks} |`));
console.log(`| median | ${median(runsOf.map((o) => o.firstFrame)).toFixed(0)} | ${median(runsOf.map((o) => o.dcl)).toFixed(0)} | ${median(runsOf.map((o) => o.load)).toFixed(0)} | | |`);
});
