// Scenarios 1-5: default render, click-select, gizmo drag, nx change (degree elevation), undo/redo.
import { describe, expect, it, vi } from 'vitest';
import { screenshot, editorPerScenario } from './harness.js';
import { hook, snapshot, typeInto, clickButton } from './editorDriver.js';
import { dragGizmoAxis } from './gizmoDrag.js';
import { decodePng, pixelStats } from './png.js';
import { inside, latticeScreenBox, panelBox, sizeOf } from './measure.js';
import { maxAbsDifference } from '../assets/pointSets.js';
import type { Page } from 'playwright-core';

// Software WebGL on a loaded 2-core machine: each scenario gets minutes, not the default 30 s.
vi.setConfig({ testTimeout: 180_000, hookTimeout: 180_000 });

const withEditor = editorPerScenario();

/** The control point drawn farthest from the lattice's screen centre and clear of the panel: easy to hit. */
async function outlyingPoint(page: Page): Promise<number> {
  const box = await latticeScreenBox(page);
  const panel = await panelBox(page);
  let best = 0, bestDistance = -1;
  const n = await hook(page, 'controlPointCount');
  for (let i = 0; i < n; i++) {
    const p = await hook(page, 'controlPointToScreen', i);
    if (panel && inside(p, { x: panel.x - 30, y: panel.y - 30, width: panel.width + 60, height: panel.height + 60 })) continue;
    const d = Math.hypot(p[0] - box.centre[0], p[1] - box.centre[1]);
    if (d > bestDistance) { best = i; bestDistance = d; }
  }
  return best;
}

async function expectMatchesCore(page: Page): Promise<void> {
  const deformed = await hook(page, 'deformedPositions');
  const expected = await hook(page, 'expectedPositions');
  expect(deformed.length).toBe(expected.length);
  expect(maxAbsDifference(deformed, expected)).toBeLessThanOrEqual(1e-4 * sizeOf(expected));
}

describe('editor interaction', () => {
  it('1. renders a shaded, non-blank model inside a 4×4×4 lattice, not hidden by the panel', async () => {
    await withEditor(async ({ page }) => {
      expect(await hook(page, 'controlPointCount')).toBe(64);
      const info = await hook(page, 'modelInfo');
      expect(info.vertices).toBeGreaterThan(0);
      expect(info.meshes).toBeGreaterThan(0);
      const image = decodePng(await screenshot(page, '01-default'));
      const lattice = await latticeScreenBox(page);
      const whole = pixelStats(image);
      const model = pixelStats(image, lattice);
      expect(whole.fraction, 'share of the viewport that is not background').toBeGreaterThan(0.03);
      expect(model.fraction, 'share of the lattice box that is drawn').toBeGreaterThan(0.15);
      expect(model.shades, 'distinct shades in the model area (lit, not flat)').toBeGreaterThan(40);
      const panel = await panelBox(page);
      expect(panel, 'lil-gui panel').toBeDefined();
      expect(inside(lattice.centre, panel!), 'the panel covers the middle of the model').toBe(false);
      expect(lattice.width).toBeGreaterThan(100); // the model is framed at a usable size
      await expectMatchesCore(page);
    });
  });

  it('2-3. clicking a control point selects it; dragging the gizmo arrow moves it and deforms the model exactly', async () => {
    await withEditor(async ({ page }) => {
      const index = await outlyingPoint(page);
      const [x, y] = await hook(page, 'controlPointToScreen', index);
      await page.mouse.click(x, y);
      await page.waitForFunction((i) => (window as any).__latticework.selection().includes(i), index, { polling: 50 });
      expect(await hook(page, 'selection')).toEqual([index]);
      await screenshot(page, '02-selected');

      const before = await snapshot(page);
      const handles = await hook(page, 'gizmoHandles');
      const midDrag: number[] = [];
      const midDragAxes: string[] = [];
      const drag = await dragGizmoAxis(page, index, 70, async (attempt) => {
        // wait for the frame after the last move, so the screenshot shows the drag as the user sees it
        await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
        midDrag[attempt] = await hook(page, 'gizmoHandles');
        midDragAxes[attempt] = await hook(page, 'dragAxes');
        await screenshot(page, '03-gizmo-drag-held');
      });
      await screenshot(page, '03-gizmo-drag');
      expect(drag, 'no press on a gizmo translate arrow moved the selected point').toBeDefined();
      // while dragged the gizmo is out of the frame and the dragged axis is drawn as a line (as Blender
      // does); after the release every handle is back and the line gone
      expect(handles).toBeGreaterThan(0);
      expect(midDrag[drag!.attempts]).toBe(0);
      expect(midDragAxes[drag!.attempts]).toBe('XYZ'[drag!.axis]);
      expect(await hook(page, 'gizmoHandles')).toBe(handles);
      expect(await hook(page, 'dragAxes')).toBe('');
      const moved = drag!.after.map((v, c) => v - drag!.before[c]);
      // A translate-arrow drag moves along that one world axis only.
      moved.forEach((d, c) => { if (c !== drag!.axis) expect(Math.abs(d)).toBeLessThan(1e-9); });
      expect(Math.abs(moved[drag!.axis])).toBeGreaterThan(0.01);
      const after = await snapshot(page);
      expect(maxAbsDifference(before.positions, after.positions), 'the model did not move').toBeGreaterThan(1e-3);
      await expectMatchesCore(page);

      // The drag is one undo step.
      await page.keyboard.press('Control+z');
      await page.waitForFunction((json) => (window as any).__latticework.latticeJson() === json, before.lattice, { polling: 50 });
      expect(maxAbsDifference((await snapshot(page)).positions, before.positions)).toBeLessThanOrEqual(1e-6 * sizeOf(before.positions));
    });
  });

  it('3b. moveControlPoints moves exactly by delta and keeps the mesh equal to the core evaluation', async () => {
    await withEditor(async ({ page }) => {
      const before = await snapshot(page);
      const p = await hook(page, 'controlPoint', 21);
      await hook(page, 'moveControlPoints', [21, 22], [0.3, -0.2, 0.25]);
      const q = await hook(page, 'controlPoint', 21);
      q.forEach((v, c) => expect(v).toBeCloseTo(p[c] + [0.3, -0.2, 0.25][c], 9));
      expect(maxAbsDifference(before.positions, await hook(page, 'deformedPositions'))).toBeGreaterThan(1e-3);
      await expectMatchesCore(page);
      const stats = await hook(page, 'stats');
      expect(stats.vertices).toBe(before.info.vertices);
      expect(Number.isFinite(stats.lastUpdateMs)).toBe(true);
    });
  });

  it('4. raising nx (typed into the panel) keeps the deformed shape: exact Bernstein degree elevation', async () => {
    await withEditor(async ({ page }) => {
      const json = JSON.parse(await hook(page, 'latticeJson'));
      expect(JSON.stringify(json.basis)).toMatch(/bernstein/);
      await hook(page, 'moveControlPoints', [21, 42], [0.35, 0.25, -0.2]);
      const before = await hook(page, 'deformedPositions');
      await typeInto(page, 'nx', '6');
      await page.waitForFunction(() => (window as any).__latticework.controlPointCount() === 96, undefined, { polling: 50 });
      expect(JSON.parse(await hook(page, 'latticeJson')).counts).toEqual([6, 4, 4]);
      const after = await hook(page, 'deformedPositions');
      expect(after.length).toBe(before.length);
      expect(maxAbsDifference(before, after)).toBeLessThanOrEqual(1e-4 * sizeOf(before));
      await expectMatchesCore(page);
      await screenshot(page, '04-nx-6');
    });
  });

  it('5. undo and redo (keys and buttons) restore exact lattice states and positions', async () => {
    await withEditor(async ({ page }) => {
      const s0 = await snapshot(page);
      await hook(page, 'moveControlPoints', [5], [0.2, 0.1, 0]);
      const s1 = await snapshot(page);
      await hook(page, 'moveControlPoints', [10, 11], [0, -0.3, 0.15]);
      const s2 = await snapshot(page);
      const tolerance = 1e-6 * sizeOf(s0.positions);
      const expectState = async (s: typeof s0, step: string) => {
        await page.waitForFunction((json) => (window as any).__latticework.latticeJson() === json, s.lattice, { polling: 50 })
          .catch(() => undefined);
        const now = await snapshot(page);
        expect(now.lattice, `lattice after ${step}`).toBe(s.lattice);
        expect(maxAbsDifference(now.positions, s.positions), `positions after ${step}`).toBeLessThanOrEqual(tolerance);
      };
      await page.keyboard.press('Control+z');
      await expectState(s1, 'Ctrl+Z');
      await page.keyboard.press('Control+z');
      await expectState(s0, 'second Ctrl+Z');
      await page.keyboard.press('Control+Shift+z');
      await expectState(s1, 'Ctrl+Shift+Z');
      await page.keyboard.press('Control+y');
      await expectState(s2, 'Ctrl+Y');
      await clickButton(page, 'Undo');
      await expectState(s1, 'the Undo button');
      await clickButton(page, 'Redo');
      await expectState(s2, 'the Redo button');
      await screenshot(page, '05-undo-redo');
    });
  });
});

describe('editor chrome', () => {
  it('"?" toggles the help overlay; "Import…" opens a file chooser; #stats shows the vertex count', async () => {
    await withEditor(async ({ page }) => {
      const visible = () => page.evaluate(() => {
        const el = document.getElementById('help');
        return !!el && !el.hidden && getComputedStyle(el).display !== 'none' && el.getBoundingClientRect().height > 0;
      });
      expect(await visible()).toBe(false);
      await page.keyboard.press('?');
      await page.waitForFunction(() => !!document.getElementById('help')?.getBoundingClientRect().height, undefined, { polling: 50 });
      expect(await visible()).toBe(true);
      expect(await page.locator('#help').textContent()).toMatch(/Ctrl\+Z|undo/i);
      await screenshot(page, '00-help-overlay');
      await page.keyboard.press('?');
      await page.waitForFunction(() => !document.getElementById('help')?.getBoundingClientRect().height, undefined, { polling: 50 });

      const [chooser] = await Promise.all([page.waitForEvent('filechooser'), clickButton(page, 'Import…')]);
      expect(chooser.isMultiple()).toBe(false);
      const info = await hook(page, 'modelInfo');
      const stats = (await page.locator('#stats').textContent()) ?? '';
      expect(stats.replace(/[,\s]/g, '')).toContain(String(info.vertices));
    });
  });
});
