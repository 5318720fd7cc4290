// Export never freezes the editor: a 500k-vertex imported model exported in its own format (src/io in
// the worker) and converted (full evaluation and three.js exporter in the worker) with no main-thread
// task over 100 ms while the export runs (a long-task observer), a progress box with Cancel, and a
// cancelled export that downloads nothing and leaves the editor as it was.
import { afterAll, beforeAll, describe, expect, it, vi } from 'vitest';
import type { Download, Page } from 'playwright-core';
import { screenshot, startEditorHarness, type EditorHarness, type EditorPage } from './harness.js';
import { longTaskLimitMs } from './measure.js';
import { download, hook, waitForMessage, waitForModelChange } from './editorDriver.js';
import { writeGridPly } from './bigModel.js';

vi.setConfig({ testTimeout: 600_000, hookTimeout: 600_000 });

/** 710² = 504,100 vertices, 1,005,362 triangles. */
const GRID = 710;

let harness: EditorHarness;
let editor: EditorPage;
let page: Page;

beforeAll(async () => {
  harness = await startEditorHarness();
  editor = await harness.open();
  page = editor.page;
  const before = await hook(page, 'modelInfo');
  await page.setInputFiles('#file-input', writeGridPly(GRID));
  await waitForModelChange(page, before);
  await hook(page, 'moveControlPoints', [21, 22, 42], [0.1, 0.15, 0.1]);
});

afterAll(async () => {
  await editor?.close();
  await harness?.close();
});

/** Starts collecting main-thread long tasks (PerformanceObserver 'longtask': every task over 50 ms). */
async function observeLongTasks(): Promise<void> {
  await page.evaluate(() => {
    const w = window as unknown as { __longTasks: number[]; __longTaskObserver?: PerformanceObserver; __frames: string[]; __frameObserver?: PerformanceObserver };
    w.__longTaskObserver?.disconnect();
    w.__longTasks = [];
    w.__longTaskObserver = new PerformanceObserver((list) => { for (const e of list.getEntries()) w.__longTasks.push(e.duration); });
    w.__longTaskObserver.observe({ type: 'longtask' });
    // which scripts ran in a long frame (long-animation-frame): named in the failure message
    w.__frameObserver?.disconnect();
    w.__frames = [];
    w.__frameObserver = new PerformanceObserver((list) => {
      for (const e of list.getEntries() as (PerformanceEntry & { scripts: { invoker: string; sourceFunctionName: string; sourceURL: string; sourceCharPosition: number; duration: number }[] })[]) {
        if (e.duration > 100) w.__frames.push(`${Math.round(e.duration)} ms: ${e.scripts.map((x) => `${x.invoker} ${x.sourceFunctionName} ${x.sourceURL.split('/').pop()}:${x.sourceCharPosition} ${Math.round(x.duration)} ms`).join('; ') || 'no script'}`);
      }
    });
    w.__frameObserver.observe({ type: 'long-animation-frame' });
  });
}

/** The long tasks since observeLongTasks (after the observer's queue is flushed), and the long frames' scripts. */
async function longTasks(): Promise<{ tasks: number[]; frames: string[] }> {
  return page.evaluate(() => {
    const w = window as unknown as { __longTasks: number[]; __longTaskObserver: PerformanceObserver; __frames: string[]; __frameObserver: PerformanceObserver };
    for (const e of w.__longTaskObserver.takeRecords()) w.__longTasks.push(e.duration);
    w.__longTaskObserver.disconnect();
    w.__frameObserver.disconnect();
    return { tasks: w.__longTasks.map(Math.round), frames: w.__frames };
  });
}

/** Lets the page go quiet (two frames and an idle callback) so earlier work is not counted. */
async function settle(): Promise<void> {
  await page.evaluate(() => new Promise<void>((ok) => requestAnimationFrame(() => requestAnimationFrame(() => requestIdleCallback(() => ok(), { timeout: 5000 })))));
}

describe('export never freezes the editor', () => {
  it.each([['PLY', 'its own file through src/io'], ['OBJ', 'converted: full evaluation and three.js exporter']])(
    'a 504k-vertex model as %s (%s): no main-thread task over 100 ms while it runs', async (format) => {
      const info = await hook(page, 'modelInfo');
      expect(info.vertices).toBe(GRID * GRID);
      await settle();
      await observeLongTasks();
      const file = await download(page, `Export ${format}`);
      const { tasks, frames } = await longTasks();
      console.log(`export ${format} of ${info.vertices} vertices: ${file.bytes.length} bytes, long tasks ${JSON.stringify(tasks)} ms`);
      expect(file.name).toBe(`big-grid-deformed.${format.toLowerCase()}`);
      expect(file.bytes.length).toBeGreaterThan(GRID * GRID * 12);
      expect(Math.max(0, ...tasks), `main-thread tasks during the export: ${JSON.stringify(tasks)} ms; long frames ran ${frames.join(' | ')}`).toBeLessThanOrEqual(longTaskLimitMs(100));
      expect(frames, 'long frames').toBeDefined();
      await page.locator('#export-progress').waitFor({ state: 'detached' });
    });

  it('shows a progress box with Cancel; Cancel downloads nothing and leaves the editor as it was', async () => {
    const lattice = await hook(page, 'latticeJson');
    const undo = await hook(page, 'undoLabel');
    const info = await hook(page, 'modelInfo');
    const downloads: Download[] = [];
    const onDownload = (d: Download) => downloads.push(d);
    page.on('download', onDownload);
    // hold the worker's script while Cancel is pressed, so the export cannot finish first
    let release: () => void = () => {};
    const held = new Promise<void>((ok) => { release = ok; });
    let asked = false;
    await page.route(/exportWorker-[^/]*\.js$/, async (route) => { asked = true; await held; await route.continue().catch(() => {}); /* the page may have dropped it */ });
    try {
      await page.locator('#toolbar').getByRole('button', { name: 'Export GLB', exact: true }).click();
      const box = page.locator('#export-progress');
      await box.waitFor({ state: 'visible' });
      expect(await box.getAttribute('aria-label')).toBe('Exporting big-grid-deformed.glb');
      await box.getByRole('button', { name: 'Cancel' }).click();
      await box.waitFor({ state: 'detached' });
      const message = await waitForMessage(page, /cancelled/);
      expect(message).toEqual({ text: 'Export GLB cancelled', isError: false });
      expect(asked, 'the export asked for its worker').toBe(true);
      release();
      await page.unroute(/exportWorker-[^/]*\.js$/);
      // the next export runs (so a late download from the cancelled one would have arrived by now)
      const next = await download(page, 'Export STL');
      expect(next.name).toBe('big-grid-deformed.stl');
      expect(downloads.map((d) => d.suggestedFilename())).toEqual(['big-grid-deformed.stl']);
      expect(await hook(page, 'latticeJson')).toBe(lattice);
      expect(await hook(page, 'undoLabel')).toBe(undo);
      expect(await hook(page, 'modelInfo')).toEqual(info);
      expect(editor.errors.filter((e) => e.startsWith('pageerror'))).toEqual([]);
    } finally {
      release();
      page.off('download', onDownload);
    }
  });

  it('the progress box while an export runs (screenshot: deforming n%, then writing)', async () => {
    await page.locator('#toolbar').getByRole('button', { name: 'Export GLB', exact: true }).click();
    const box = page.locator('#export-progress');
    await page.waitForFunction(() => Number(document.getElementById('export-progress')?.dataset.percent ?? 0) > 0
      || /writing/.test(document.getElementById('export-progress')?.textContent ?? ''), undefined, { polling: 20 });
    await screenshot(page, 'export-progress');
    await box.waitFor({ state: 'detached' });
    await waitForMessage(page, /Exported big-grid-deformed\.glb/);
  });
});
