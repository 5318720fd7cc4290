// The outside `falloff` mode in the panel (issue 18 part 2, Editor): the outside dropdown offers it, its
// distance slider shows the faint shell (the lattice box grown by the distance) while it moves, and the
// distance and curve are undo steps in the lattice.
import { describe, expect, it, vi } from 'vitest';
import { editorPerScenario, screenshot } from './harness.js';
import { controller, hook, waitForModelChange } from './editorDriver.js';

vi.setConfig({ testTimeout: 300_000, hookTimeout: 180_000 });

const withEditor = editorPerScenario();

describe('outside falloff in the panel', () => {
  it('picks falloff, shows the shell while the distance moves, keeps distance and curve', async () => {
    await withEditor(async ({ page }) => {
      const before = await hook(page, 'modelInfo');
      await page.evaluate(() => void (window as any).__latticework.setModel('box'));
      await waitForModelChange(page, before);
      expect(await hook(page, 'backend'), 'the default backend: the shader takes the falloff mode').toBe('gpu');
      const shown = () => page.evaluate(() => [...document.querySelectorAll<HTMLElement>('.lil-controller')]
        .find((c) => c.querySelector('.lil-name')?.textContent?.trim() === 'falloff distance')?.style.display !== 'none');
      expect(await shown(), 'no distance before the mode is falloff').toBe(false);
      await (await controller(page, 'outside', 'Lattice')).locator('select').selectOption('falloff');
      await page.waitForFunction(() => JSON.parse((window as any).__latticework.latticeJson()).outside === 'falloff');
      const start = JSON.parse(await hook(page, 'latticeJson'));
      expect(await shown()).toBe(true);
      expect(start.falloff.distance).toBeGreaterThan(0);
      expect(start.falloff.curve ?? 'smooth').toBe('smooth');

      // typing a distance moves the slider: the shell shows the box grown by it
      const input = (await controller(page, 'falloff distance', 'Lattice')).locator('input').first();
      const d = Number((start.falloff.distance * 2).toFixed(3));
      await input.fill(String(d));
      await page.waitForFunction(() => (window as any).__latticework.falloffShell().visible);
      const shell = await hook(page, 'falloffShell');
      const [ox, oy, oz] = start.origin as number[];
      const ax = start.axes as number[][];
      // the box fitted on world axes: its grown corners are origin − d and origin + axes + d
      // (the slider keeps its value on its step: 1/1000 of the longest edge)
      const step = Math.max(...ax.map((a) => Math.hypot(a[0]!, a[1]!, a[2]!))) / 1000;
      expect(Math.abs(shell.box[0]! - (ox! - d))).toBeLessThanOrEqual(step);
      expect(Math.abs(shell.box[1]! - (oy! - d))).toBeLessThanOrEqual(step);
      expect(Math.abs(shell.box[5]! - (oz! + ax[2]![2]! + d))).toBeLessThanOrEqual(step);
      await screenshot(page, 'falloff-01-shell');
      await input.press('Enter');
      await page.waitForFunction(([want, tol]) => Math.abs(JSON.parse((window as any).__latticework.latticeJson()).falloff?.distance - want!) <= tol!, [d, step]);
      expect(await hook(page, 'undoLabel')).toBe('Outside falloff');
      await page.waitForFunction(() => !(window as any).__latticework.falloffShell().visible, undefined, { timeout: 10_000 });

      await (await controller(page, 'falloff curve', 'Lattice')).locator('select').selectOption('linear');
      await page.waitForFunction(() => JSON.parse((window as any).__latticework.latticeJson()).falloff?.curve === 'linear');
      await page.keyboard.press('Control+z');
      await page.waitForFunction(() => (JSON.parse((window as any).__latticework.latticeJson()).falloff?.curve ?? 'smooth') === 'smooth');
    });
  });
});
