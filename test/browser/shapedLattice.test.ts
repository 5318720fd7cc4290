// Issue 20 (Editor): a cylindrical lattice picked in the panel, drawn as rings and spokes, a control point
// dragged with the mouse deforms the model (on the CPU while the GPU backend refuses shaped lattices),
// undo, ring select, and a reload keeps the shape.
import { describe, expect, it, vi } from 'vitest';
import type { Page } from 'playwright-core';
import { editorPerScenario, READY_TIMEOUT, screenshot, waitForReady } from './harness.js';
import { clickButton, controller, hook, snapshot, waitForMessage } from './editorDriver.js';
import { dragGizmoAxis } from './gizmoDrag.js';
import { inside, latticeScreenBox, panelBox } from './measure.js';
import { waitForSavedState } from './savedState.js';

vi.setConfig({ testTimeout: 300_000, hookTimeout: 180_000 });

const withEditor = editorPerScenario();

const lattice = (page: Page) => page.evaluate(() => JSON.parse((window as any).__latticework.latticeJson()));

/** An outer-ring point far from the lattice's screen centre and clear of the panel (easy to click). */
async function outerPoint(page: Page, counts: number[]): Promise<number> {
  const box = await latticeScreenBox(page);
  const panel = await panelBox(page);
  const [nx, ny, nz] = counts as [number, number, number];
  let best = -1, bestDistance = -1;
  for (let j = 0; j < ny; j++) for (const k of [0, nz - 1]) {
    const q = ((nx - 1) * ny + j) * nz + k;
    const p = await hook(page, 'controlPointToScreen', q);
    if (panel && inside(p, { x: panel.x - 30, y: panel.y - 30, width: panel.width + 60, height: panel.height + 60 })) continue;
    const d = Math.hypot(p[0] - box.centre[0], p[1] - box.centre[1]);
    if (d > bestDistance) { best = q; bestDistance = d; }
  }
  return best;
}

describe('cylindrical lattice in the editor', () => {
  it('picks cylinder, drags a point with the mouse, selects its ring, undoes, and a reload keeps the shape', async () => {
    await withEditor(async ({ page }) => {
      const startBackend = await hook(page, 'backend');
      await (await controller(page, 'shape', 'Lattice')).locator('select').selectOption('cylinder');
      await page.waitForFunction(() => JSON.parse((window as any).__latticework.latticeJson()).shape?.kind === 'cylinder');
      const cyl = await lattice(page);
      expect(cyl.counts).toEqual([4, 8, 4]);
      expect(await hook(page, 'undoLabel')).toBe('Lattice shape');
      // the GPU backend refuses shaped lattices until its shader takes them: the model deforms on the CPU
      const backend = await hook(page, 'backend');
      if (startBackend === 'gpu' && backend === 'cpu') await waitForMessage(page, /cylinder lattice on the CPU/);
      await screenshot(page, 'shaped-01-cylinder');

      // the Selection folder names the index axes for the shape; a click then "Select ring" takes the ring
      const q = await outerPoint(page, cyl.counts);
      const [x, y] = await hook(page, 'controlPointToScreen', q);
      await page.mouse.click(x, y);
      await page.waitForFunction((i) => (window as any).__latticework.selection().includes(i), q, { polling: 50 });
      await clickButton(page, 'Select ring (j)', 'Selection');
      const nz = cyl.counts[2], ny = cyl.counts[1];
      const i = Math.floor(q / (ny * nz)), k = q % nz;
      const ring = Array.from({ length: ny }, (_, j) => (i * ny + j) * nz + k);
      await page.waitForFunction((n) => (window as any).__latticework.selection().length === n, ny, { polling: 50 });
      expect([...await hook(page, 'selection')].sort((a, b) => a - b)).toEqual(ring);
      await screenshot(page, 'shaped-02-ring-selected');

      // back to the one point; drag it with the gizmo arrow: the model deforms as the core says
      await page.mouse.click(x, y);
      await page.waitForFunction((i) => { const s = (window as any).__latticework.selection(); return s.length === 1 && s[0] === i; }, q, { polling: 50 });
      const before = await snapshot(page);
      const drag = await dragGizmoAxis(page, q, 70);
      expect(drag, 'no press on a gizmo arrow moved the point').toBeDefined();
      const after = await snapshot(page);
      const expected = await hook(page, 'expectedPositions');
      const moved = Math.max(...after.positions.map((v, n) => Math.abs(v - before.positions[n]!)));
      expect(moved, 'the model deformed').toBeGreaterThan(1e-3);
      const off = Math.max(...after.positions.map((v, n) => Math.abs(v - expected[n]!)));
      expect(off, 'the model as the core evaluates the cylinder').toBeLessThan(1e-4 * Math.max(...expected.map(Math.abs)));
      await screenshot(page, 'shaped-03-dragged');

      // undo puts the point back; redo the drag for the reload
      await page.keyboard.press('Control+z');
      await page.waitForFunction((t) => (window as any).__latticework.latticeJson() === t, before.lattice, { polling: 50 });
      expect(JSON.parse(before.lattice).shape.kind).toBe('cylinder');
      await page.keyboard.press('Control+Shift+z');
      await page.waitForFunction((t) => (window as any).__latticework.latticeJson() === t, after.lattice, { polling: 50 });

      expect(await waitForSavedState(page, { lattice: after.lattice }), 'autosave of the cylinder').toBe(true);
      await page.reload({ waitUntil: 'load', timeout: READY_TIMEOUT });
      await waitForReady(page);
      const reloaded = await snapshot(page);
      expect(JSON.parse(reloaded.lattice)).toEqual(JSON.parse(after.lattice));
      expect(Math.max(...reloaded.positions.map((v, n) => Math.abs(v - after.positions[n]!)))).toBeLessThan(1e-4 * Math.max(...expected.map(Math.abs)));
      await screenshot(page, 'shaped-04-reloaded');

      // a sphere: rings of latitude and meridians (its polar axis k), then a box again
      await (await controller(page, 'shape', 'Lattice')).locator('select').selectOption('sphere');
      await page.waitForFunction(() => JSON.parse((window as any).__latticework.latticeJson()).shape?.kind === 'sphere');
      expect(await hook(page, 'undoLabel')).toBe('Lattice shape');
      await screenshot(page, 'shaped-05-sphere');
      // a box again: back on the backend the page started on
      await (await controller(page, 'shape', 'Lattice')).locator('select').selectOption('box');
      await page.waitForFunction(() => (JSON.parse((window as any).__latticework.latticeJson()).shape?.kind ?? 'box') === 'box');
      await page.waitForFunction((b) => (window as any).__latticework.backend() === b, startBackend, { polling: 50 });
    });
  });
});
