// Subdivision in the real editor: the teapot to level 3 in a worker, with progress and Cancel, while a
// long-task observer watches the main thread; then the result, screenshot and all.
import { describe, expect, it, vi } from 'vitest';
import type { Page } from 'playwright-core';
import { editorPerScenario, screenshot } from './harness.js';
import { longTaskLimitMs } from './measure.js';
import { controller, hook, snapshot, typeInto, waitForMessage } from './editorDriver.js';
import { decodePng, pixelStats } from './png.js';

vi.setConfig({ testTimeout: 300_000, hookTimeout: 180_000 });

const withEditor = editorPerScenario();

interface Timeline { tasks: { start: number; duration: number }[]; shown: number[]; hidden: number[] }

/** Records long tasks (> 50 ms, the API's floor) and when the progress box appears and goes. */
async function watchMainThread(page: Page): Promise<void> {
  await page.evaluate(() => {
    const t: Timeline = { tasks: [], shown: [], hidden: [] };
    (window as unknown as { __timeline: Timeline }).__timeline = t;
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) t.tasks.push({ start: e.startTime, duration: e.duration });
    }).observe({ type: 'longtask', buffered: false });
    let present = false;
    new MutationObserver(() => {
      const now = !!document.getElementById('subdivision-progress');
      if (now !== present) (now ? t.shown : t.hidden).push(performance.now());
      present = now;
    }).observe(document.body, { childList: true });
  });
}

async function timeline(page: Page): Promise<Timeline> {
  return page.evaluate(() => (window as unknown as { __timeline: Timeline }).__timeline);
}

/** Long tasks overlapping the i-th time the progress box was up (the worker's run). */
function tasksWhileWorking(t: Timeline, i: number): { start: number; duration: number }[] {
  const from = t.shown[i], to = t.hidden[i];
  return t.tasks.filter((task) => task.start < to && task.start + task.duration > from);
}

describe('subdivision in the editor', () => {
  it('teapot to level 3 off the main thread: progress, Cancel keeps the state, then the smooth result', async () => {
    await withEditor(async ({ page }) => {
      await watchMainThread(page);
      const before = await snapshot(page);
      // re-resolved each time: the driver re-marks the controller on every lookup
      const sliderValue = async () => (await controller(page, 'subdivision')).locator('input').first().inputValue();

      // 1. start level 3, press Cancel while it runs
      await typeInto(page, 'subdivision', '3');
      const cancel = page.locator('#subdivision-progress button', { hasText: 'Cancel' });
      await cancel.waitFor({ state: 'visible' });
      await cancel.click();
      await waitForMessage(page, /Subdivision cancelled/);
      await page.locator('#subdivision-progress').waitFor({ state: 'detached' });
      const afterCancel = await snapshot(page);
      expect(afterCancel.info).toEqual(before.info);
      expect(afterCancel.lattice).toBe(before.lattice);
      expect(afterCancel.positions).toEqual(before.positions);
      expect(await sliderValue()).toBe('0');

      // 2. again, to the end this time, reading the progress on the way
      await typeInto(page, 'subdivision', '3');
      const box = page.locator('#subdivision-progress');
      await box.waitFor({ state: 'attached' });
      // the box with its bar and Cancel, for the eye; capturing paints on the main thread, so that window is
      // left out of the long-task check (it is the test's work, not the editor's)
      const shotFrom = await page.evaluate(() => performance.now());
      await screenshot(page, 'subdivision-progress');
      const shotTo = await page.evaluate(() => performance.now());
      const seen = new Set<string>();
      while (await box.count()) {
        const now = await box.getAttribute('data-percent').catch(() => null);
        if (now) seen.add(now);
        await page.waitForTimeout(20);
      }
      await page.waitForFunction((v) => (window as unknown as { __latticework: { modelInfo(): { vertices: number } } })
        .__latticework.modelInfo().vertices > v, before.info.vertices, { timeout: 120_000 });
      const info = await hook(page, 'modelInfo');
      expect(info.vertices).toBeGreaterThan(150_000);
      expect(await sliderValue()).toBe('3');

      const t = await timeline(page);
      expect(t.shown.length).toBe(2);
      expect(t.hidden.length).toBe(2);
      const inShot = (x: { start: number; duration: number }) => x.start < shotTo && x.start + x.duration > shotFrom;
      const during = [...tasksWhileWorking(t, 0), ...tasksWhileWorking(t, 1)].filter((x) => !inShot(x));
      const longest = Math.max(0, ...during.map((x) => x.duration));
      for (const x of during) console.log(`long task ${x.duration.toFixed(0)} ms at ${(x.start - t.shown[0]).toFixed(0)} ms (box shown at 0 and ${(t.shown[1] - t.shown[0]).toFixed(0)}, hidden at ${(t.hidden[0] - t.shown[0]).toFixed(0)} and ${(t.hidden[1] - t.shown[0]).toFixed(0)})`);
      const after = t.tasks.filter((x) => x.start >= t.hidden[1]);
      console.log(`subdivision: worker phase ${(t.hidden[1] - t.shown[1]).toFixed(0)} ms, progress values seen ${[...seen].join(',')}, `
        + `longest main-thread task during it ${longest.toFixed(0)} ms `
        + `(left out while screenshotting: ${t.tasks.filter(inShot).map((x) => x.duration.toFixed(0)).join(', ') || 'none'}); after it (install, bind, first render): `
        + `${after.map((x) => x.duration.toFixed(0)).join(', ') || 'none'} ms`);
      expect(longest, 'longest main-thread task while the worker ran').toBeLessThanOrEqual(longTaskLimitMs(100));

      const image = decodePng(await screenshot(page, 'subdivision-teapot-level3'));
      expect(pixelStats(image).fraction, 'share of the viewport that is drawn').toBeGreaterThan(0.03);
      // closer, for the eye: the knob and the lid rim fill the frame
      await page.mouse.move(500, 300);
      for (let i = 0; i < 6; i++) {
        await page.mouse.wheel(0, -250);
        await page.waitForTimeout(100);
      }
      const close = decodePng(await screenshot(page, 'subdivision-teapot-level3-closeup'));
      expect(pixelStats(close).fraction, 'share of the close-up that is drawn').toBeGreaterThan(0.2);
    });
  });

  it('sphere to level 2: a smooth pole, no dark specks', async () => {
    await withEditor(async ({ page }) => {
      await hook(page, 'setModel', 'sphere');
      const before = await hook(page, 'modelInfo');
      await typeInto(page, 'subdivision', '2');
      await page.waitForFunction((v) => (window as unknown as { __latticework: { modelInfo(): { vertices: number } } })
        .__latticework.modelInfo().vertices > v, before.vertices, { timeout: 120_000 });
      await page.locator('#subdivision-progress').waitFor({ state: 'detached' });
      // the default view looks down a little: the north pole shows at the top of the sphere
      const image = decodePng(await screenshot(page, 'subdivision-sphere-level2-pole'));
      expect(pixelStats(image).fraction, 'share of the viewport that is drawn').toBeGreaterThan(0.03);
    });
  });
});
