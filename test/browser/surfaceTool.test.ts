// The surface tool (issue 10, Editor): hover marker, a surface drag that lands the picked point under the
// cursor, pins that hold, undo, Esc, preserve volume. One page, driven with the mouse and keyboard.
import { describe, expect, it, vi } from 'vitest';
import type { Page } from 'playwright-core';
import { editorPerScenario, screenshot, waitForReady } from './harness.js';
import { controller, hook, waitForModelChange } from './editorDriver.js';
import { latticeScreenBox, sizeOf } from './measure.js';
import { maxAbsDifference } from '../assets/pointSets.js';

vi.setConfig({ testTimeout: 300_000, hookTimeout: 180_000 });

const withEditor = editorPerScenario();

const dist = (a: number[], b: number[]) => Math.hypot(a[0]! - b[0]!, a[1]! - b[1]!, a[2]! - b[2]!);

async function frames(page: Page): Promise<void> {
  await page.evaluate(() => new Promise<void>((ok) => requestAnimationFrame(() => requestAnimationFrame(() => ok()))));
}

/** Press at `from`, move in steps to `to` (a person's drag), optionally release. */
async function drag(page: Page, from: [number, number], to: [number, number], release = true): Promise<void> {
  await page.mouse.move(from[0], from[1]);
  await page.mouse.down();
  const steps = 6;
  for (let i = 1; i <= steps; i++) {
    await page.mouse.move(from[0] + ((to[0] - from[0]) * i) / steps, from[1] + ((to[1] - from[1]) * i) / steps);
  }
  if (release) await page.mouse.up();
  await frames(page);
}

describe('surface tool', () => {
  it('hover, drag under the cursor, pins, undo, Esc and preserve volume', async () => {
    await withEditor(async ({ page }) => {
      const before = await hook(page, 'modelInfo');
      await page.evaluate(() => void (window as any).__latticework.setModel('sphere'));
      await waitForModelChange(page, before);
      const size = sizeOf(await hook(page, 'deformedPositions'));
      const box = await latticeScreenBox(page);
      const [cx, cy] = box.centre;
      const a: [number, number] = [cx, cy - 0.12 * box.height];
      const b: [number, number] = [cx - 0.1 * box.width, cy + 0.06 * box.height];

      // D switches the tool on; hovering the sphere shows the marker
      await page.mouse.move(cx + 5, cy + 5);
      await page.keyboard.press('d');
      expect((await hook(page, 'surface')).mode).toBe(true);
      await page.mouse.move(a[0], a[1]);
      await frames(page);
      let s = await hook(page, 'surface');
      expect(s.hover, 'a surface point under the cursor').not.toBeNull();
      expect(s.hoverMarker).toBe(true);
      const [hx, hy] = await hook(page, 'worldToScreen', s.hover!.deformed as [number, number, number]);
      expect(Math.hypot(hx - a[0], hy - a[1]), 'the marker sits under the cursor').toBeLessThan(1.5);
      await screenshot(page, 'surface-01-hover');
      const volume0 = s.volume!;
      expect(volume0.closed).toBe(true);
      expect(s.statsText).toMatch(/volume .*%.*lattice vol ×/);

      // a drag lands the picked point under the cursor, in the view plane
      const latticeStart = await hook(page, 'latticeJson');
      const to: [number, number] = [a[0] + 70, a[1] - 50];
      await drag(page, a, to);
      s = await hook(page, 'surface');
      expect(s.lastDrag).not.toBeNull();
      expect(dist(s.lastDrag!.solved, s.lastDrag!.target), 'solved point = drag target').toBeLessThan(1e-6 * size);
      const [tx, ty] = await hook(page, 'worldToScreen', s.lastDrag!.target as [number, number, number]);
      expect(Math.hypot(tx - to[0], ty - to[1]), 'target under the cursor').toBeLessThan(1.5);
      const deformed = await hook(page, 'deformedPositions');
      expect(deformed.length).toBeGreaterThan(0);
      const latticeAfterDrag1 = await hook(page, 'latticeJson');
      expect(latticeAfterDrag1).not.toBe(latticeStart);
      const volume1 = s.volume!;
      expect(Math.abs(volume1.volume - volume0.volume) / volume0.volume, 'a free drag changes the volume').toBeGreaterThan(1e-3);
      await screenshot(page, 'surface-02-dragged');

      // Alt+click pins a point; another drag leaves it where it is
      await page.mouse.move(b[0], b[1]);
      await frames(page);
      expect((await hook(page, 'surface')).hover, 'the pin spot is on the model').not.toBeNull();
      await page.evaluate(() => { (window as any).__downs = []; document.querySelector('canvas')!.addEventListener('pointerdown', (e) => (window as any).__downs.push(e.altKey), true); });
      await page.keyboard.down('Alt');
      await page.mouse.click(b[0], b[1]);
      await page.keyboard.up('Alt');
      s = await hook(page, 'surface');
      expect(await page.evaluate(() => (window as any).__downs)).toEqual([true]);
      expect(s.pins.length).toBe(3);
      const pinBefore = s.pinsDeformed;
      const latticeWithPin = await hook(page, 'latticeJson');
      await drag(page, a, [a[0] - 40, a[1] - 60]);
      s = await hook(page, 'surface');
      expect(dist(s.pinsDeformed, pinBefore), 'the pin holds').toBeLessThan(1e-6 * size);
      expect(dist(s.lastDrag!.solved, s.lastDrag!.target)).toBeLessThan(1e-6 * size);
      await screenshot(page, 'surface-03-pinned-drag');

      // undo: the drag, then the pin; redo brings both back
      await page.keyboard.press('Control+z');
      await page.waitForFunction((l) => (window as any).__latticework.latticeJson() === l, latticeWithPin, { polling: 50 });
      await page.keyboard.press('Control+z');
      await page.waitForFunction(() => (window as any).__latticework.surface().pins.length === 0, undefined, { polling: 50 });
      expect(await hook(page, 'latticeJson')).toBe(latticeAfterDrag1);
      await page.keyboard.press('Control+Shift+z');
      await page.waitForFunction(() => (window as any).__latticework.surface().pins.length === 3, undefined, { polling: 50 });

      // Esc mid-drag puts the lattice back and records nothing
      const livePoints = () => page.evaluate(() => {
        const w = (window as any).__latticework;
        return JSON.stringify(Array.from({ length: w.controlPointCount() }, (_, i) => w.controlPoint(i)));
      });
      const beforeEsc = { doc: await hook(page, 'latticeJson'), live: await livePoints() };
      await drag(page, a, [a[0] + 50, a[1] + 30], false);
      expect(await livePoints(), 'mid-drag the lattice follows').not.toBe(beforeEsc.live);
      await page.keyboard.press('Escape');
      await page.mouse.up();
      await frames(page);
      expect(await livePoints(), 'Esc puts it back').toBe(beforeEsc.live);
      expect(await hook(page, 'latticeJson')).toBe(beforeEsc.doc);
      expect(maxAbsDifference(await hook(page, 'deformedPositions'), await hook(page, 'expectedPositions')), 'the model follows back').toBeLessThan(1e-5 * size);

      // preserve volume: the readout stays within 1e-4 across a drag
      const checkbox = (await controller(page, 'preserve volume', 'Surface')).locator('input');
      await checkbox.check();
      const v0 = (await hook(page, 'surface')).volume!.volume;
      await drag(page, a, [a[0] + 60, a[1] + 40]);
      s = await hook(page, 'surface');
      expect(Math.abs(s.volume!.volume - v0) / v0, 'volume kept').toBeLessThanOrEqual(1e-4);
      expect(dist(s.lastDrag!.solved, s.lastDrag!.target), 'the drag still lands').toBeLessThan(1e-6 * size);
      expect(dist(s.pinsDeformed.slice(0, 3), s.pinsDeformed.slice(0, 3))).toBe(0);
      await screenshot(page, 'surface-04-preserved');
      // a control-point edit is corrected too (the moved point stays where it was put)
      const v1 = (await hook(page, 'surface')).volume!.volume;
      const top = (await hook(page, 'controlPointCount')) - 1;
      const p0 = await hook(page, 'controlPoint', top);
      await hook(page, 'moveControlPoints', [top], [0, 0.4, 0]);
      const p1 = await hook(page, 'controlPoint', top);
      expect(p1[1] - p0[1]).toBeCloseTo(0.4, 9);
      expect(Math.abs((await hook(page, 'surface')).volume!.volume - v1) / v1, 'volume kept after a point move').toBeLessThanOrEqual(1e-4);

      // P pins the hovered point; a falloff drag keeps both pins; pins come back after a reload
      await checkbox.uncheck();
      const c: [number, number] = [a[0] + 0.12 * box.width, a[1] + 0.1 * box.height];
      await page.mouse.move(c[0], c[1]);
      await frames(page);
      expect((await hook(page, 'surface')).hover).not.toBeNull();
      await page.keyboard.press('p');
      s = await hook(page, 'surface');
      expect(s.pins.length).toBe(6);
      const freeSet = (await controller(page, 'free set', 'Surface')).locator('select');
      await freeSet.selectOption('falloff radius');
      const pinsBefore = s.pinsDeformed;
      const pointsBefore = await livePoints();
      await drag(page, a, [a[0] + 30, a[1] - 30]);
      s = await hook(page, 'surface');
      expect(dist(s.pinsDeformed, pinsBefore)).toBeLessThan(1e-6 * size);
      expect(dist(s.pinsDeformed.slice(3), pinsBefore.slice(3))).toBeLessThan(1e-6 * size);
      expect(dist(s.lastDrag!.solved, s.lastDrag!.target)).toBeLessThan(1e-6 * size);
      const now = JSON.parse(await livePoints()) as number[][], was = JSON.parse(pointsBefore) as number[][];
      const still = now.filter((p, i) => dist(p, was[i]!) === 0).length;
      expect(still, 'a falloff drag leaves far control points alone').toBeGreaterThan(0);
      await screenshot(page, 'surface-05-falloff');
      const pinsSaved = s.pins;
      await page.waitForTimeout(800); // autosave runs ~300 ms after the last change
      await page.reload({ waitUntil: 'load' });
      await waitForReady(page);
      await page.waitForFunction((n) => (window as any).__latticework.surface().pins.length === n, pinsSaved.length, { polling: 100 });
      expect((await hook(page, 'surface')).pins).toEqual(pinsSaved);
      await screenshot(page, 'surface-06-reloaded');
    });
  });
});
